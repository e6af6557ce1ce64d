# organize: converted from caelan/pybullet-planning, problems/json/organize.json (commit d536384; MIT (Copyright (c) 2019 Caelan Garrett))
# by `tampbench import pybullet-planning`. The robot is tampbench's (a holonomic base with two
# Panda arms, side grasps) standing where the file's PR2 stands.
# Approximations:
#   - `floor`: its floor slab left out (the robot stands on z = 0)
#   - `objc3` narrowed from 8.2 x 8.2 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `objc2` narrowed from 8.2 x 8.2 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `objc1` narrowed from 8.2 x 8.2 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `objq` narrowed from 8.2 x 8.2 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `objp` narrowed from 8.2 x 8.2 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `objs` narrowed from 8.8 x 8.8 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `objr` narrowed from 10.6 x 10.6 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `obja1` narrowed from 8.2 x 8.2 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `obja3` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `obja2` narrowed from 7.6 x 7.6 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `obje` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `objd` narrowed from 8.2 x 8.2 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `objg` narrowed from 8.8 x 8.8 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `objf` narrowed from 10.6 x 10.6 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `obji` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `objh` narrowed from 8.2 x 8.2 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `objk` narrowed from 8.8 x 8.8 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `objj` narrowed from 10.6 x 10.6 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `objm` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `objl` narrowed from 8.2 x 8.2 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `objo` narrowed from 8.8 x 8.8 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `objn` narrowed from 10.6 x 10.6 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `objb1` narrowed from 9.4 x 9.4 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `objb2` narrowed from 9.8 x 9.8 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `objb3` narrowed from 9.6 x 9.6 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - names lowercased (and other characters made `_`) for PDDL
domain: tabletop-v0
name: organize  # the family's name: a report plots its files against their number of objects
source:
  repository: caelan/pybullet-planning
  path: problems/json/organize.json
  commit: d536384dca2c890bbbdb5c14f07a3b7580201d8a
  licence: MIT (Copyright (c) 2019 Caelan Garrett)
  sha256: 912ecd826057a2a9deb7818efdd32b7fd8a328debe50df70143e2f6ef8d29965
approximations:
  - "`floor`: its floor slab left out (the robot stands on z = 0)"
  - "`objc3` narrowed from 8.2 x 8.2 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`objc2` narrowed from 8.2 x 8.2 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`objc1` narrowed from 8.2 x 8.2 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`objq` narrowed from 8.2 x 8.2 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`objp` narrowed from 8.2 x 8.2 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`objs` narrowed from 8.8 x 8.8 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`objr` narrowed from 10.6 x 10.6 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`obja1` narrowed from 8.2 x 8.2 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`obja3` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`obja2` narrowed from 7.6 x 7.6 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`obje` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`objd` narrowed from 8.2 x 8.2 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`objg` narrowed from 8.8 x 8.8 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`objf` narrowed from 10.6 x 10.6 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`obji` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`objh` narrowed from 8.2 x 8.2 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`objk` narrowed from 8.8 x 8.8 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`objj` narrowed from 10.6 x 10.6 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`objm` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`objl` narrowed from 8.2 x 8.2 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`objo` narrowed from 8.8 x 8.8 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`objn` narrowed from 10.6 x 10.6 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`objb1` narrowed from 9.4 x 9.4 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`objb2` narrowed from 9.8 x 9.8 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`objb3` narrowed from 9.6 x 9.6 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "names lowercased (and other characters made `_`) for PDDL"
robot_start: [0.0, 0.0, 0.0]  # base x, y, yaw (m, m, rad)
surfaces:  # table tops: centre x, y, sides along x and y, top height (m)
  table2: {center: [0.0, 1.4375], size: [1.875, 0.375], height: 0.75}
  table3: {center: [0.0, -1.4375], size: [1.875, 0.375], height: 0.75}
  table1: {center: [1.4375, 0.0], size: [0.375, 1.875], height: 0.75}
  table4: {center: [-1.4375, 0.0], size: [0.375, 1.575], height: 0.75}
regions:  # on a surface: x_min, x_max, y_min, y_max (m)
  bin1: {surface: table4, box: [-1.625, -1.25, -0.75, -0.25]}
  bin3: {surface: table4, box: [-1.625, -1.25, 0.25, 0.75]}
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
  table2:
    boxes:
      - [0.9375, 0.1875, 0.375, 0.0, 1.4375, 0.375, 0.0]
  table3:
    boxes:
      - [0.9375, 0.1875, 0.375, 0.0, -1.4375, 0.375, 0.0]
  table1:
    boxes:
      - [0.1875, 0.9375, 0.375, 1.4375, 0.0, 0.375, 0.0]
  table4:
    boxes:
      - [0.1875, 0.7875, 0.375, -1.4375, 0.0, 0.375, 0.0]
objects:  # movable, on a surface: box [half x, y, z] or cylinder [r, h]; at [x, y, yaw]
  objc3: {box: [0.035, 0.035, 0.05], at: [0.5, -1.4375, 1.5708], surface: table3}
  objc2: {box: [0.035, 0.035, 0.05], at: [1.4375, 0.3125, -3.14159], surface: table1}
  objc1: {box: [0.035, 0.035, 0.05], at: [-0.625, -1.5625, 1.5708], surface: table3}
  objq: {box: [0.035, 0.035, 0.05], at: [-1.5625, -0.625, 3.14159], surface: table4}
  objp: {box: [0.035, 0.035, 0.05], at: [1.3125, 0.15, -3.14159], surface: table1}
  objs: {box: [0.035, 0.035, 0.05], at: [1.4625, 0.5, 3.14159], surface: table1}
  objr: {box: [0.035, 0.035, 0.05], at: [0.1625, -1.3875, 1.5708], surface: table3}
  obja1: {box: [0.035, 0.035, 0.05], at: [-1.3125, 0.4375, 3.14159], surface: table4}
  obja3: {box: [0.035, 0.035, 0.05], at: [-0.5625, 1.5, 0.0], surface: table2}
  obja2: {box: [0.035, 0.035, 0.05], at: [0.125, 1.3125, 1.5708], surface: table2}
  obje: {box: [0.035, 0.035, 0.05], at: [0.0625, -1.5625, 0.0], surface: table3}
  objd: {box: [0.035, 0.035, 0.05], at: [1.3125, -0.5625, 3.14159], surface: table1}
  objg: {box: [0.035, 0.035, 0.05], at: [-0.5625, -1.35, 1.5708], surface: table3}
  objf: {box: [0.035, 0.035, 0.05], at: [-0.4375, -1.4375, 1.5708], surface: table3}
  obji: {box: [0.035, 0.035, 0.05], at: [1.375, -0.125, 0.0], surface: table1}
  objh: {box: [0.035, 0.035, 0.05], at: [1.3125, -0.3125, 3.14159], surface: table1}
  objk: {box: [0.035, 0.035, 0.05], at: [-0.1875, 1.35, -3.14159], surface: table2}
  objj: {box: [0.035, 0.035, 0.05], at: [-1.5625, 0.625, -3.14159], surface: table4}
  objm: {box: [0.035, 0.035, 0.05], at: [-0.5, 1.375, 0.0], surface: table2}
  objl: {box: [0.035, 0.035, 0.05], at: [1.3125, 0.3125, 3.14159], surface: table1}
  objo: {box: [0.035, 0.035, 0.05], at: [1.4375, -0.35, 3.14159], surface: table1}
  objn: {box: [0.035, 0.035, 0.05], at: [0.375, 1.5625, 1.5708], surface: table2}
  objb1: {box: [0.035, 0.035, 0.05], at: [1.5625, 0.25, 1.5708], surface: table1}
  objb2: {box: [0.035, 0.035, 0.05], at: [-0.0625, 1.4375, 1.5708], surface: table2}
  objb3: {box: [0.035, 0.035, 0.05], at: [1.5625, -0.625, -3.14159], surface: table1}
goal:
  regions:
    obja1: bin1
    obja2: bin2
    obja3: bin3
    objb1: bin1
    objb2: bin2
    objb3: bin3
    objc1: bin1
    objc2: bin2
    objc3: bin3
seeds: [0]  # the scene is fixed: every seed gives the same one (a run's planner seed seeds the pose generators)
