# sink_stove_2_12: converted from caelan/pybullet-planning, problems/json/sink_stove_2_12.json (commit d536384; MIT (Copyright (c) 2019 Caelan Garrett))
# by `tampbench import pybullet-planning`. The robot is tampbench's (a holonomic base with two
# Panda arms, side grasps) standing where the file's PR2 stands.
# Approximations:
#   - `floorwalls`: its floor slab left out (the robot stands on z = 0)
#   - `blue0` narrowed from 7.1 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `green0` narrowed from 7.1 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `red0` narrowed from 7.1 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `red1` narrowed from 7.1 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `red2` narrowed from 7.1 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `red3` narrowed from 7.1 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `red4` narrowed from 7.1 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `red5` narrowed from 7.1 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `red6` narrowed from 7.1 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `red7` narrowed from 7.1 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `red8` narrowed from 7.1 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `red9` narrowed from 7.1 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `red10` narrowed from 7.1 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `red11` narrowed from 7.1 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
domain: tabletop-v0
name: sink_stove  # the family's name: a report plots its files against their number of objects
source:
  repository: caelan/pybullet-planning
  path: problems/json/sink_stove_2_12.json
  commit: d536384dca2c890bbbdb5c14f07a3b7580201d8a
  licence: MIT (Copyright (c) 2019 Caelan Garrett)
  sha256: b5a89c925d2d04e1c40cac0b1a91ed5972048fae6afdfe5525456988595390aa
approximations:
  - "`floorwalls`: its floor slab left out (the robot stands on z = 0)"
  - "`blue0` narrowed from 7.1 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`green0` narrowed from 7.1 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`red0` narrowed from 7.1 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`red1` narrowed from 7.1 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`red2` narrowed from 7.1 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`red3` narrowed from 7.1 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`red4` narrowed from 7.1 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`red5` narrowed from 7.1 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`red6` narrowed from 7.1 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`red7` narrowed from 7.1 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`red8` narrowed from 7.1 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`red9` narrowed from 7.1 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`red10` narrowed from 7.1 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`red11` narrowed from 7.1 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
robot_start: [0.0, 0.0, 0.0]  # base x, y, yaw (m, m, rad)
surfaces:  # table tops: centre x, y, sides along x and y, top height (m)
  table1: {center: [2, 0.0], size: [0.61, 1.503], height: 0.77}
  table2: {center: [-2, 0.0], size: [0.61, 1.503], height: 0.77}
  sink1: {center: [-0.5, 2], size: [0.6, 0.6], height: 0.8, kind: sink}
  stove1: {center: [0.5, 2], size: [0.6, 0.6], height: 0.8, kind: stove}
regions: {}
obstacles:  # fixed: boxes [half x, y, z, centre x, y, z, yaw], cylinders [r, h, x, y, z, yaw]
  floorwalls:
    boxes:
      - [2.5, 0.01, 0.2, 0.0, -2.5, 0.2, 0.0]
      - [2.5, 0.01, 0.2, 0.0, 2.5, 0.2, 0.0]
      - [0.01, 2.5, 0.2, 2.5, 0.0, 0.2, 0.0]
      - [0.01, 2.5, 0.2, -2.5, 0.0, 0.2, 0.0]
  table1:
    boxes:
      - [0.305, 0.7515, 0.385, 2, 0.0, 0.385, 0.0]
  table2:
    boxes:
      - [0.305, 0.7515, 0.385, -2, 0.0, 0.385, 0.0]
  sink1:
    boxes:
      - [0.3, 0.3, 0.4, -0.5, 2, 0.4, 0.0]
  stove1:
    boxes:
      - [0.3, 0.3, 0.4, 0.5, 2, 0.4, 0.0]
objects:  # movable, on a surface: box [half x, y, z] or cylinder [r, h]; at [x, y, yaw]
  blue0: {box: [0.035, 0.025, 0.075], at: [1.91781, -0.4624, 2.47731], surface: table1}
  green0: {box: [0.035, 0.025, 0.075], at: [-1.76183, -0.55219, -3.03885], surface: table2}
  red0: {box: [0.035, 0.025, 0.075], at: [-0.2771, 2.22509, 1.03647], surface: sink1}
  red1: {box: [0.035, 0.025, 0.075], at: [-0.7554, 2.14944, 2.90316], surface: sink1}
  red2: {box: [0.035, 0.025, 0.075], at: [-0.60066, 1.90118, -2.87668], surface: sink1}
  red3: {box: [0.035, 0.025, 0.075], at: [-0.30884, 1.78511, -1.33013], surface: sink1}
  red4: {box: [0.035, 0.025, 0.075], at: [-0.5107, 2.0066, 1.53114], surface: sink1}
  red5: {box: [0.035, 0.025, 0.075], at: [0.56641, 2.08594, -1.60249], surface: stove1}
  red6: {box: [0.035, 0.025, 0.075], at: [0.36997, 1.77233, -2.67923], surface: stove1}
  red7: {box: [0.035, 0.025, 0.075], at: [0.39387, 2.11874, -1.06902], surface: stove1}
  red8: {box: [0.035, 0.025, 0.075], at: [0.58921, 2.20749, 1.67049], surface: stove1}
  red9: {box: [0.035, 0.025, 0.075], at: [0.375, 1.96964, 2.10178], surface: stove1}
  red10: {box: [0.035, 0.025, 0.075], at: [-2.16335, 0.34062, -2.57808], surface: table2}
  red11: {box: [0.035, 0.025, 0.075], at: [1.9166, 0.60327, 1.63492], surface: table1}
goal:
  regions: {}
  poses:  # the object's centre x, y and its yaw at the end (m, m, rad)
    blue0: [1.91781, -0.4624, 2.47731]  # where it starts
    green0: [-1.76183, -0.55219, -3.03885]  # where it starts
  cleaned: [blue0]  # put down on a sink
  cooked: [green0]  # put down on a stove once cleaned
seeds: [0]  # the scene is fixed: every seed gives the same one (a run's planner seed seeds the pose generators)
