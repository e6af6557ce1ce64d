# exists_hold_obs_2: converted from caelan/pybullet-planning, problems/json/exists_hold_obs_2.json (commit d536384; MIT (Copyright (c) 2019 Caelan Garrett))
# by `tampbench import pybullet-planning`. The robot is tampbench's (a holonomic base with two
# Panda arms, side grasps) standing where the file's PR2 stands.
# Approximations:
#   - `floor`: its floor slab left out (the robot stands on z = 0)
#   - `green1` narrowed from 7.1 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `red1` narrowed from 7.1 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `green2` narrowed from 7.1 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `table2` is a surface: `green2` stands on it
#   - `green3` narrowed from 7.1 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `table3` is a surface: `green3` stands on it
#   - `green4` narrowed from 7.1 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
domain: tabletop-v0
name: exists_hold_obs  # the family's name: a report plots its files against their number of objects
source:
  repository: caelan/pybullet-planning
  path: problems/json/exists_hold_obs_2.json
  commit: d536384dca2c890bbbdb5c14f07a3b7580201d8a
  licence: MIT (Copyright (c) 2019 Caelan Garrett)
  sha256: 15215b5a1e43a18aa7f37feff4e918bd56b28989c600b2d2b70869e37664390b
approximations:
  - "`floor`: its floor slab left out (the robot stands on z = 0)"
  - "`green1` narrowed from 7.1 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`red1` narrowed from 7.1 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`green2` narrowed from 7.1 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`table2` is a surface: `green2` stands on it"
  - "`green3` narrowed from 7.1 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`table3` is a surface: `green3` stands on it"
  - "`green4` narrowed from 7.1 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
robot_start: [-0.5, 1.75, 3.14159]  # base x, y, yaw (m, m, rad)
surfaces:  # table tops: centre x, y, sides along x and y, top height (m)
  table1: {center: [-2, 1.75], size: [0.6, 1.2], height: 0.7479}
  table2: {center: [0.5, 1.75], size: [0.6, 1.2], height: 0.7479}
  table3: {center: [4, 1.75], size: [0.6, 1.2], height: 0.7479}
regions: {}
obstacles:  # fixed: boxes [half x, y, z, centre x, y, z, yaw], cylinders [r, h, x, y, z, yaw]
  walls:
    boxes:
      - [3.5, 0.01, 0.2, 1, -2.5, 0.2, 0.0]
      - [3.5, 0.01, 0.2, 1, 2.5, 0.2, 0.0]
      - [0.01, 2.5, 0.2, 4.5, 0.0, 0.2, 0.0]
      - [0.01, 2.5, 0.2, -2.5, 0.0, 0.2, 0.0]
      - [0.1, 1.75, 1, 0.0, 0.75, 1, 0.0]
  table1:
    boxes:
      - [0.3, 0.6, 0.015, -2, 1.75, 0.7329, 0.0]
    cylinders:
      - [0.027, 0.71, -1.78, 1.23, 0.3629, 0.0]
      - [0.027, 0.71, -2.22, 1.23, 0.3629, 0.0]
      - [0.027, 0.71, -2.22, 2.27, 0.3629, 0.0]
      - [0.027, 0.71, -1.78, 2.27, 0.3629, 0.0]
  table2:
    boxes:
      - [0.3, 0.6, 0.015, 0.5, 1.75, 0.7329, 0.0]
    cylinders:
      - [0.027, 0.71, 0.72, 1.23, 0.3629, 0.0]
      - [0.027, 0.71, 0.28, 1.23, 0.3629, 0.0]
      - [0.027, 0.71, 0.28, 2.27, 0.3629, 0.0]
      - [0.027, 0.71, 0.72, 2.27, 0.3629, 0.0]
  table3:
    boxes:
      - [0.3, 0.6, 0.015, 4, 1.75, 0.7329, 0.0]
    cylinders:
      - [0.027, 0.71, 4.22, 1.23, 0.3629, 0.0]
      - [0.027, 0.71, 3.78, 1.23, 0.3629, 0.0]
      - [0.027, 0.71, 3.78, 2.27, 0.3629, 0.0]
      - [0.027, 0.71, 4.22, 2.27, 0.3629, 0.0]
objects:  # movable, on a surface: box [half x, y, z] or cylinder [r, h]; at [x, y, yaw]
  green1: {box: [0.035, 0.025, 0.075], at: [-2.2, 1.75, 0.0], surface: table1}
  red1: {box: [0.035, 0.025, 0.075], at: [-2.1, 1.75, 0.0], surface: table1}
  green2: {box: [0.035, 0.025, 0.075], at: [0.3, 1.75, 0.0], surface: table2}
  green3: {box: [0.035, 0.025, 0.075], at: [3.82244, 1.52848, 3.04551], surface: table3}
  green4: {box: [0.035, 0.025, 0.075], at: [3.82831, 2.29613, -0.47963], surface: table3}
goal:
  regions: {}
  holding: {class: green, objects: [green1, green2, green3, green4]}  # any one of them
  config: initial  # the base back where it started
seeds: [0]  # the scene is fixed: every seed gives the same one (a run's planner seed seeds the pose generators)
