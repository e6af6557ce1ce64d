# sink_stove_4_16: converted from caelan/pybullet-planning, problems/json/sink_stove_4_16.json (commit d536384; MIT (Copyright (c) 2019 Caelan Garrett))
# by `tampbench import pybullet-planning`. The robot is tampbench's (a holonomic base with two
# Panda arms, side grasps) standing where the file's PR2 stands.
# Approximations:
#   - `floorwalls`: its floor slab left out (the robot stands on z = 0)
#   - `blue0` narrowed from 7.1 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `blue1` narrowed from 7.1 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `green0` narrowed from 7.1 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `green1` narrowed from 7.1 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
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
  path: problems/json/sink_stove_4_16.json
  commit: d536384dca2c890bbbdb5c14f07a3b7580201d8a
  licence: MIT (Copyright (c) 2019 Caelan Garrett)
  sha256: f1b42a465a08ed5f803733ebc5da7781ece648b15e43639c9d18025f3677abee
approximations:
  - "`floorwalls`: its floor slab left out (the robot stands on z = 0)"
  - "`blue0` narrowed from 7.1 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`blue1` narrowed from 7.1 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`green0` narrowed from 7.1 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`green1` narrowed from 7.1 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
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
  blue0: {box: [0.035, 0.025, 0.075], at: [1.75003, 0.30841, 1.92586], surface: table1}
  blue1: {box: [0.035, 0.025, 0.075], at: [1.75438, 0.61785, 3.08337], surface: table1}
  green0: {box: [0.035, 0.025, 0.075], at: [-2.21106, 0.53725, 1.68597], surface: table2}
  green1: {box: [0.035, 0.025, 0.075], at: [-2.16725, -0.58171, 2.0237], surface: table2}
  red0: {box: [0.035, 0.025, 0.075], at: [-0.41247, 2.24937, -1.20288], surface: sink1}
  red1: {box: [0.035, 0.025, 0.075], at: [-0.32167, 2.05206, -0.25979], surface: sink1}
  red2: {box: [0.035, 0.025, 0.075], at: [-0.4927, 1.78015, -1.87586], surface: sink1}
  red3: {box: [0.035, 0.025, 0.075], at: [-0.60112, 1.98764, 1.44795], surface: sink1}
  red4: {box: [0.035, 0.025, 0.075], at: [-0.72321, 2.24608, -2.49047], surface: sink1}
  red5: {box: [0.035, 0.025, 0.075], at: [0.64531, 2.2496, 0.27946], surface: stove1}
  red6: {box: [0.035, 0.025, 0.075], at: [0.29425, 2.23568, -0.62488], surface: stove1}
  red7: {box: [0.035, 0.025, 0.075], at: [0.44536, 1.84782, 1.54651], surface: stove1}
  red8: {box: [0.035, 0.025, 0.075], at: [0.74685, 1.77438, -1.50842], surface: stove1}
  red9: {box: [0.035, 0.025, 0.075], at: [0.56052, 2.05553, -2.27292], surface: stove1}
  red10: {box: [0.035, 0.025, 0.075], at: [2.21307, -0.39746, 2.14462], surface: table1}
  red11: {box: [0.035, 0.025, 0.075], at: [-2.05771, -0.51652, -2.12628], surface: table2}
  red12: {box: [0.035, 0.025, 0.075], at: [1.93682, -0.17809, -1.99697], surface: table1}
  red13: {box: [0.035, 0.025, 0.075], at: [1.90331, -0.01308, 1.95444], surface: table1}
  red14: {box: [0.035, 0.025, 0.075], at: [1.81132, -0.46074, -1.6144], surface: table1}
  red15: {box: [0.035, 0.025, 0.075], at: [-2.206, 0.26202, -0.26673], surface: table2}
goal:
  regions: {}
  poses:  # the object's centre x, y and its yaw at the end (m, m, rad)
    blue0: [1.75003, 0.30841, 1.92586]  # where it starts
    blue1: [1.75438, 0.61785, 3.08337]  # where it starts
    green0: [-2.21106, 0.53725, 1.68597]  # where it starts
    green1: [-2.16725, -0.58171, 2.0237]  # where it starts
  cleaned: [blue0, blue1]  # put down on a sink
  cooked: [green0, green1]  # put down on a stove once cleaned
seeds: [0]  # the scene is fixed: every seed gives the same one (a run's planner seed seeds the pose generators)
