# sink_stove_2_8: converted from caelan/pybullet-planning, problems/json/sink_stove_2_8.json (commit d536384; MIT (Copyright (c) 2019 Caelan Garrett))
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
domain: tabletop-v0
name: sink_stove  # the family's name: a report plots its files against their number of objects
source:
  repository: caelan/pybullet-planning
  path: problems/json/sink_stove_2_8.json
  commit: d536384dca2c890bbbdb5c14f07a3b7580201d8a
  licence: MIT (Copyright (c) 2019 Caelan Garrett)
  sha256: 656ea58287226d602a43a5d8621e015131e93689a505f7f67c0c4c1129b5ec9a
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
  blue0: {box: [0.035, 0.025, 0.075], at: [1.86696, 0.6479, 0.5356], surface: table1}
  green0: {box: [0.035, 0.025, 0.075], at: [-1.89079, 0.5786, 2.59003], surface: table2}
  red0: {box: [0.035, 0.025, 0.075], at: [-0.69772, 2.07928, -3.06962], surface: sink1}
  red1: {box: [0.035, 0.025, 0.075], at: [-0.30479, 2.00122, -2.07167], surface: sink1}
  red2: {box: [0.035, 0.025, 0.075], at: [-0.25308, 2.20296, 1.81906], surface: sink1}
  red3: {box: [0.035, 0.025, 0.075], at: [-0.51401, 2.23718, -2.22004], surface: sink1}
  red4: {box: [0.035, 0.025, 0.075], at: [-0.67313, 1.91334, -0.48314], surface: sink1}
  red5: {box: [0.035, 0.025, 0.075], at: [0.48733, 1.76581, 0.67983], surface: stove1}
  red6: {box: [0.035, 0.025, 0.075], at: [0.42831, 2.18648, 3.04863], surface: stove1}
  red7: {box: [0.035, 0.025, 0.075], at: [0.45197, 1.8857, -0.11025], surface: stove1}
goal:
  regions: {}
  poses:  # the object's centre x, y and its yaw at the end (m, m, rad)
    blue0: [1.86696, 0.6479, 0.5356]  # where it starts
    green0: [-1.89079, 0.5786, 2.59003]  # where it starts
  cleaned: [blue0]  # put down on a sink
  cooked: [green0]  # put down on a stove once cleaned
seeds: [0]  # the scene is fixed: every seed gives the same one (a run's planner seed seeds the pose generators)
