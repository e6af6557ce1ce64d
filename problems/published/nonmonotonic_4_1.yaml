# nonmonotonic_4_1: converted from caelan/pybullet-planning, problems/json/nonmonotonic_4_1.json (commit d536384; MIT (Copyright (c) 2019 Caelan Garrett))
# by `tampbench import pybullet-planning`. The robot is tampbench's (a holonomic base with two
# Panda arms, side grasps) standing where the file's PR2 stands.
# Approximations:
#   - `floorwalls`: its floor slab left out (the robot stands on z = 0)
#   - `green0` narrowed from 5.0 x 10.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `blue0` narrowed from 5.0 x 10.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `cyan0` narrowed from 5.0 x 10.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `blue1` narrowed from 5.0 x 10.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `cyan1` narrowed from 5.0 x 10.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `blue2` narrowed from 5.0 x 10.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `cyan2` narrowed from 5.0 x 10.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `blue3` narrowed from 5.0 x 10.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `cyan3` narrowed from 5.0 x 10.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
domain: tabletop-v0
name: nonmonotonic  # the family's name: a report plots its files against their number of objects
source:
  repository: caelan/pybullet-planning
  path: problems/json/nonmonotonic_4_1.json
  commit: d536384dca2c890bbbdb5c14f07a3b7580201d8a
  licence: MIT (Copyright (c) 2019 Caelan Garrett)
  sha256: 8883ea640d4e77afc841e2d749b2a650e545708a7d760b5843d6435f6a0ca520
approximations:
  - "`floorwalls`: its floor slab left out (the robot stands on z = 0)"
  - "`green0` narrowed from 5.0 x 10.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`blue0` narrowed from 5.0 x 10.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`cyan0` narrowed from 5.0 x 10.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`blue1` narrowed from 5.0 x 10.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`cyan1` narrowed from 5.0 x 10.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`blue2` narrowed from 5.0 x 10.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`cyan2` narrowed from 5.0 x 10.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`blue3` narrowed from 5.0 x 10.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`cyan3` narrowed from 5.0 x 10.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
robot_start: [0.0, 0.0, 0.0]  # base x, y, yaw (m, m, rad)
surfaces:  # table tops: centre x, y, sides along x and y, top height (m)
  table1: {center: [1.75, 0.0], size: [0.61, 1.503], height: 0.7679}
  table2: {center: [0.0, -1.75], size: [1.503, 0.61], height: 0.7679}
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
      - [0.305, 0.7515, 0.02, 1.75, 0.0, 0.7479, 0.0]
    cylinders:
      - [0.02, 0.75, 1.5, 0.7, 0.3729, 1.5708]
      - [0.02, 0.75, 1.5, -0.7, 0.3729, 1.5708]
      - [0.02, 0.75, 2, 0.7, 0.3729, 1.5708]
      - [0.02, 0.75, 2, -0.7, 0.3729, 1.5708]
  table2:
    boxes:
      - [0.7515, 0.305, 0.02, 0.0, -1.75, 0.7479, 0.0]
    cylinders:
      - [0.02, 0.75, 0.7, -1.5, 0.3729, 0.0]
      - [0.02, 0.75, -0.7, -1.5, 0.3729, 0.0]
      - [0.02, 0.75, 0.7, -2, 0.3729, 0.0]
      - [0.02, 0.75, -0.7, -2, 0.3729, 0.0]
  obst1:
    boxes:
      - [0.05, 0.75, 0.1, 1.75, 0.0, 0.8689, 0.0]
  obst2:
    boxes:
      - [0.75, 0.05, 0.1, 0.0, -1.75, 0.8689, 0.0]
objects:  # movable, on a surface: box [half x, y, z] or cylinder [r, h]; at [x, y, yaw]
  green0: {box: [0.025, 0.035, 0.1], at: [1.65, -0.5625, 0.0], surface: table1}
  blue0: {box: [0.025, 0.035, 0.1], at: [1.55, -0.5625, 0.0], surface: table1}
  cyan0: {box: [0.025, 0.035, 0.1], at: [-0.5625, -1.55, 1.5708], surface: table2}
  blue1: {box: [0.025, 0.035, 0.1], at: [1.55, -0.1875, 0.0], surface: table1}
  cyan1: {box: [0.025, 0.035, 0.1], at: [-0.1875, -1.55, 1.5708], surface: table2}
  blue2: {box: [0.025, 0.035, 0.1], at: [1.55, 0.1875, 0.0], surface: table1}
  cyan2: {box: [0.025, 0.035, 0.1], at: [0.1875, -1.55, 1.5708], surface: table2}
  blue3: {box: [0.025, 0.035, 0.1], at: [1.55, 0.5625, 0.0], surface: table1}
  cyan3: {box: [0.025, 0.035, 0.1], at: [0.5625, -1.55, 1.5708], surface: table2}
goal:
  regions: {}
  poses:  # the object's centre x, y and its yaw at the end (m, m, rad)
    blue0: [1.55, -0.5625, 0.0]  # where it starts
    blue1: [1.55, -0.1875, 0.0]  # where it starts
    blue2: [1.55, 0.1875, 0.0]  # where it starts
    blue3: [1.55, 0.5625, 0.0]  # where it starts
    cyan0: [-0.5625, -1.55, 1.5708]  # where it starts
    cyan1: [-0.1875, -1.55, 1.5708]  # where it starts
    cyan2: [0.1875, -1.55, 1.5708]  # where it starts
    cyan3: [0.5625, -1.55, 1.5708]  # where it starts
    green0: [-0.5625, -1.65, -1.5708]
seeds: [0]  # the scene is fixed: every seed gives the same one (a run's planner seed seeds the pose generators)
