# clean: converted from caelan/pybullet-planning, problems/json/clean.json (commit d536384; MIT (Copyright (c) 2019 Caelan Garrett))
# by `tampbench import pybullet-planning`. The robot is tampbench's (a holonomic base with two
# Panda arms, side grasps) standing where the file's PR2 stands.
# Approximations:
#   - `floor`: its floor slab left out (the robot stands on z = 0)
#   - `objg` narrowed from 8.8 x 8.8 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `obja1` narrowed from 8.2 x 8.2 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `obja2` narrowed from 7.5 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `objb2` narrowed from 7.5 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `objb1` narrowed from 9.4 x 9.4 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `obje` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `objc2` narrowed from 7.5 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `objc1` narrowed from 8.2 x 8.2 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `objf` narrowed from 10.6 x 10.6 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `obji` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `objh` narrowed from 8.2 x 8.2 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `objd` narrowed from 8.2 x 8.2 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - names lowercased (and other characters made `_`) for PDDL
domain: tabletop-v0
name: clean  # the family's name: a report plots its files against their number of objects
source:
  repository: caelan/pybullet-planning
  path: problems/json/clean.json
  commit: d536384dca2c890bbbdb5c14f07a3b7580201d8a
  licence: MIT (Copyright (c) 2019 Caelan Garrett)
  sha256: ee25a668ef14a595330939eeaa16cc3d85e5880ce8028c2b920a366395070979
approximations:
  - "`floor`: its floor slab left out (the robot stands on z = 0)"
  - "`objg` narrowed from 8.8 x 8.8 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`obja1` narrowed from 8.2 x 8.2 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`obja2` narrowed from 7.5 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`objb2` narrowed from 7.5 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`objb1` narrowed from 9.4 x 9.4 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`obje` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`objc2` narrowed from 7.5 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`objc1` narrowed from 8.2 x 8.2 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`objf` narrowed from 10.6 x 10.6 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`obji` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`objh` narrowed from 8.2 x 8.2 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`objd` narrowed from 8.2 x 8.2 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "names lowercased (and other characters made `_`) for PDDL"
robot_start: [0.0, 0.0, 0.0]  # base x, y, yaw (m, m, rad)
surfaces:  # table tops: centre x, y, sides along x and y, top height (m)
  table1: {center: [1.4375, 0.0], size: [0.375, 1.875], height: 0.75}
  table4: {center: [-1.4375, 0.0], size: [0.375, 1.575], height: 0.75}
  dishwasher: {center: [0.0, 1.375], size: [0.5, 0.5], height: 0.75, kind: sink}
regions:  # on a surface: x_min, x_max, y_min, y_max (m)
  bin1: {surface: table4, box: [-1.625, -1.25, -0.75, -0.25]}
  bin2: {surface: table4, box: [-1.625, -1.25, -0.25, 0.25]}
obstacles:  # fixed: boxes [half x, y, z, centre x, y, z, yaw], cylinders [r, h, x, y, z, yaw]
  wall0:
    boxes:
      - [1.9375, 0.0625, 0.1, 0.0, -1.875, 0.1, 0.0]
  wall1:
    boxes:
      - [1.9375, 0.0625, 0.1, 0.0, 1.875, 0.1, 0.0]
  wall2:
    boxes:
      - [0.0625, 1.9375, 0.1, -1.875, 0.0, 0.1, 0.0]
  wall3:
    boxes:
      - [0.0625, 1.9375, 0.1, 1.875, 0.0, 0.1, 0.0]
  dishwasher:
    boxes:
      - [0.25, 0.25, 0.375, 0.0, 1.375, 0.375, 0.0]
  table1:
    boxes:
      - [0.1875, 0.9375, 0.375, 1.4375, 0.0, 0.375, 0.0]
  table4:
    boxes:
      - [0.1875, 0.7875, 0.375, -1.4375, 0.0, 0.375, 0.0]
  obst4:
    boxes:
      - [0.1875, 0.0375, 0.125, -1.4375, 0.75, 0.875, 0.0]
  obst3:
    boxes:
      - [0.1875, 0.0375, 0.125, -1.4375, -0.75, 0.875, 0.0]
  obst2:
    boxes:
      - [0.1875, 0.0375, 0.125, -1.4375, 0.25, 0.875, 0.0]
  obst1:
    boxes:
      - [0.1875, 0.0375, 0.125, -1.4375, -0.25, 0.875, 0.0]
objects:  # movable, on a surface: box [half x, y, z] or cylinder [r, h]; at [x, y, yaw]
  objg: {box: [0.035, 0.035, 0.05], at: [1.5625, -0.35, 3.14159], surface: table1}
  obja1: {box: [0.035, 0.035, 0.05], at: [1.3625, 0.4375, 3.14159], surface: table1}
  obja2: {box: [0.035, 0.025, 0.05], at: [1.5125, 0.4375, 1.5908], surface: table1}
  objb2: {box: [0.035, 0.025, 0.05], at: [1.4625, 0.1875, 1.9708], surface: table1}
  objb1: {box: [0.035, 0.035, 0.05], at: [1.5, -0.125, 1.5708], surface: table1}
  obje: {box: [0.035, 0.035, 0.05], at: [1.3375, -0.15, 0.0], surface: table1}
  objc2: {box: [0.035, 0.025, 0.05], at: [1.4375, -0.5625, 1.4708], surface: table1}
  objc1: {box: [0.035, 0.035, 0.05], at: [1.4375, -0.3125, 3.14159], surface: table1}
  objf: {box: [0.035, 0.035, 0.05], at: [1.4875, 0.5625, -3.14159], surface: table1}
  obji: {box: [0.035, 0.035, 0.05], at: [1.375, 0.125, 0.0], surface: table1}
  objh: {box: [0.035, 0.035, 0.05], at: [1.3125, -0.3125, 3.14159], surface: table1}
  objd: {box: [0.035, 0.035, 0.05], at: [1.3125, -0.4375, 3.14159], surface: table1}
goal:
  regions:
    obja1: bin1
    obja2: bin2
    objb1: bin1
    objb2: bin2
    objc1: bin1
    objc2: bin2
  cleaned: [obja1, objb1, objc1]  # put down on a sink
seeds: [0]  # the scene is fixed: every seed gives the same one (a run's planner seed seeds the pose generators)
