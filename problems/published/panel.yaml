# panel: converted from caelan/pybullet-planning, problems/json/panel.json (commit d536384; MIT (Copyright (c) 2019 Caelan Garrett))
# by `tampbench import pybullet-planning`. The robot is tampbench's (a holonomic base with two
# Panda arms, side grasps) standing where the file's PR2 stands.
# Approximations:
#   - `floor`: its floor slab left out (the robot stands on z = 0)
#   - `sided` narrowed from 8.2 x 8.2 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `sideb` narrowed from 12.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `sidea` narrowed from 7.5 x 6.2 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `obja` narrowed from 7.5 x 6.2 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `objb` narrowed from 7.5 x 6.2 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `objd` narrowed from 7.5 x 6.2 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `objg` narrowed from 7.5 x 6.2 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `objf` narrowed from 7.5 x 6.2 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `obji` narrowed from 10.0 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `objh` narrowed from 7.5 x 6.2 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `objc` narrowed from 7.5 x 6.2 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - names lowercased (and other characters made `_`) for PDDL
domain: tabletop-v0
name: panel  # the family's name: a report plots its files against their number of objects
source:
  repository: caelan/pybullet-planning
  path: problems/json/panel.json
  commit: d536384dca2c890bbbdb5c14f07a3b7580201d8a
  licence: MIT (Copyright (c) 2019 Caelan Garrett)
  sha256: 4e1fb9fbe11b2b1c5cb0cfdc1e95ce8c8ac63c30713931c1003874e3161f890f
approximations:
  - "`floor`: its floor slab left out (the robot stands on z = 0)"
  - "`sided` narrowed from 8.2 x 8.2 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`sideb` narrowed from 12.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`sidea` narrowed from 7.5 x 6.2 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`obja` narrowed from 7.5 x 6.2 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`objb` narrowed from 7.5 x 6.2 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`objd` narrowed from 7.5 x 6.2 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`objg` narrowed from 7.5 x 6.2 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`objf` narrowed from 7.5 x 6.2 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`obji` narrowed from 10.0 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`objh` narrowed from 7.5 x 6.2 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`objc` narrowed from 7.5 x 6.2 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "names lowercased (and other characters made `_`) for PDDL"
robot_start: [0.0, 0.0, 0.0]  # base x, y, yaw (m, m, rad)
surfaces:  # table tops: centre x, y, sides along x and y, top height (m)
  table2: {center: [-0.3125, -1.4375], size: [1.25, 0.375], height: 0.6}
  table1: {center: [1.0625, 0.0], size: [0.375, 1.375], height: 0.75}
regions:  # on a surface: x_min, x_max, y_min, y_max (m)
  middle: {surface: table1, box: [0.875, 1.25, -0.1875, 0.1875]}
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
  table2:
    boxes:
      - [0.625, 0.1875, 0.3, -0.3125, -1.4375, 0.3, 0.0]
  cabinet1:
    boxes:
      - [0.625, 0.3125, 0.6, -0.9375, 0.9375, 0.6, -2.35619]
  table1:
    boxes:
      - [0.1875, 0.6875, 0.375, 1.0625, 0.0, 0.375, 0.0]
  obst2:
    boxes:
      - [0.1875, 0.03125, 0.125, 1.0625, 0.1875, 0.875, 0.0]
  obst1:
    boxes:
      - [0.1875, 0.03125, 0.125, 1.0625, -0.1875, 0.875, 0.0]
objects:  # movable, on a surface: box [half x, y, z] or cylinder [r, h]; at [x, y, yaw]
  sided: {box: [0.035, 0.035, 0.05], at: [-0.4375, -1.4375, 1.5708], surface: table2}
  sideb: {box: [0.0625, 0.035, 0.05], at: [-0.8125, -1.5625, -3.04159], surface: table2}
  sidec: {box: [0.1, 0.025, 0.05], at: [-0.3125, -1.35, 2.24159], surface: table2}
  sidea: {box: [0.035, 0.03125, 0.05], at: [0.1875, -1.5, -2.94159], surface: table2}
  obja: {box: [0.035, 0.03125, 0.05], at: [1.125, -0.35, 0.0], surface: table1}
  objb: {box: [0.035, 0.03125, 0.05], at: [1.125, -0.475, 0.0], surface: table1}
  obje: {box: [0.09375, 0.0125, 0.05], at: [0.8875, 0.0, 1.5708], surface: table1}
  objd: {box: [0.035, 0.03125, 0.05], at: [1.125, -0.6, 0.0], surface: table1}
  objg: {box: [0.035, 0.03125, 0.05], at: [1, -0.6, 0.0], surface: table1}
  objf: {box: [0.035, 0.03125, 0.05], at: [1, -0.475, 0.0], surface: table1}
  obji: {box: [0.035, 0.025, 0.05], at: [1.125, 0.35, -3.04159], surface: table1}
  objh: {box: [0.035, 0.03125, 0.05], at: [0.9375, 0.3125, 2.84159], surface: table1}
  objc: {box: [0.035, 0.03125, 0.05], at: [1, -0.35, 0.0], surface: table1}
goal:
  regions:
    obja: middle
    obje: middle
seeds: [0]  # the scene is fixed: every seed gives the same one (a run's planner seed seeds the pose generators)
