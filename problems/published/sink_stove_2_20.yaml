# sink_stove_2_20: converted from caelan/pybullet-planning, problems/json/sink_stove_2_20.json (commit d536384; MIT (Copyright (c) 2019 Caelan Garrett))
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
#   - `red12` narrowed from 7.1 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `red13` narrowed from 7.1 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `red14` narrowed from 7.1 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `red15` narrowed from 7.1 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
domain: tabletop-v0
name: sink_stove  # the family's name: a report plots its files against their number of objects
source:
  repository: caelan/pybullet-planning
  path: problems/json/sink_stove_2_20.json
  commit: d536384dca2c890bbbdb5c14f07a3b7580201d8a
  licence: MIT (Copyright (c) 2019 Caelan Garrett)
  sha256: c47528d9b83eaff682b50d683a5692f88703f336701aa2cf83274b6a51d4e3ea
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
  - "`red12` narrowed from 7.1 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`red13` narrowed from 7.1 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`red14` narrowed from 7.1 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`red15` narrowed from 7.1 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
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
  blue0: {box: [0.035, 0.025, 0.075], at: [1.7431, 0.25408, -0.49216], surface: table1}
  green0: {box: [0.035, 0.025, 0.075], at: [-2.02998, 0.56016, 1.15059], surface: table2}
  red0: {box: [0.035, 0.025, 0.075], at: [-0.67158, 2.08867, 0.73097], surface: sink1}
  red1: {box: [0.035, 0.025, 0.075], at: [-0.3035, 2.02042, -2.97599], surface: sink1}
  red2: {box: [0.035, 0.025, 0.075], at: [-0.48776, 1.81955, -2.76535], surface: sink1}
  red3: {box: [0.035, 0.025, 0.075], at: [-0.54852, 2.16353, -1.22056], surface: sink1}
  red4: {box: [0.035, 0.025, 0.075], at: [-0.28428, 2.21359, -1.96024], surface: sink1}
  red5: {box: [0.035, 0.025, 0.075], at: [0.44979, 2.0518, -0.90138], surface: stove1}
  red6: {box: [0.035, 0.025, 0.075], at: [0.63182, 1.95362, 1.22771], surface: stove1}
  red7: {box: [0.035, 0.025, 0.075], at: [0.54237, 1.85947, -3.09118], surface: stove1}
  red8: {box: [0.035, 0.025, 0.075], at: [0.23824, 1.89463, -1.80764], surface: stove1}
  red9: {box: [0.035, 0.025, 0.075], at: [0.42207, 1.87164, 0.56937], surface: stove1}
  red10: {box: [0.035, 0.025, 0.075], at: [-1.75437, 0.05603, -1.90303], surface: table2}
  red11: {box: [0.035, 0.025, 0.075], at: [1.73709, -0.44496, -2.12297], surface: table1}
  red12: {box: [0.035, 0.025, 0.075], at: [2.04683, -0.29855, 2.519], surface: table1}
  red13: {box: [0.035, 0.025, 0.075], at: [-1.95775, -0.58322, 0.50476], surface: table2}
  red14: {box: [0.035, 0.025, 0.075], at: [1.99833, -0.008, -2.20225], surface: table1}
  red15: {box: [0.035, 0.025, 0.075], at: [2.06288, 0.71016, 0.27167], surface: table1}
goal:
  regions: {}
  poses:  # the object's centre x, y and its yaw at the end (m, m, rad)
    blue0: [1.7431, 0.25408, -0.49216]  # where it starts
    green0: [-2.02998, 0.56016, 1.15059]  # where it starts
  cleaned: [blue0]  # put down on a sink
  cooked: [green0]  # put down on a stove once cleaned
seeds: [0]  # the scene is fixed: every seed gives the same one (a run's planner seed seeds the pose generators)
