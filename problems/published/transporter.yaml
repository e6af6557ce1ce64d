# transporter: converted from caelan/pybullet-planning, problems/json/transporter.json (commit d536384; MIT (Copyright (c) 2019 Caelan Garrett))
# by `tampbench import pybullet-planning`. The robot is tampbench's (a holonomic base with two
# Panda arms, side grasps) standing where the file's PR2 stands.
# Approximations:
#   - `floor`: its floor slab left out (the robot stands on z = 0)
#   - `objc` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `obja` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `objb` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `obje` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `objd` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `objg` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `objf` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - names lowercased (and other characters made `_`) for PDDL
domain: tabletop-v0
name: transporter  # the family's name: a report plots its files against their number of objects
source:
  repository: caelan/pybullet-planning
  path: problems/json/transporter.json
  commit: d536384dca2c890bbbdb5c14f07a3b7580201d8a
  licence: MIT (Copyright (c) 2019 Caelan Garrett)
  sha256: 983a84d87dde8f19b086608e629c7ada527a06a737d31e91d22e0aa0200b9c59
approximations:
  - "`floor`: its floor slab left out (the robot stands on z = 0)"
  - "`objc` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`obja` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`objb` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`obje` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`objd` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`objg` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`objf` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "names lowercased (and other characters made `_`) for PDDL"
robot_start: [0.0, 0.0, 0.0]  # base x, y, yaw (m, m, rad)
surfaces:  # table tops: centre x, y, sides along x and y, top height (m)
  table2: {center: [-1.6875, 1.6875], size: [0.125, 0.125], height: 0.75}
  table3: {center: [1.6875, -1.6875], size: [0.125, 0.125], height: 0.75}
  table1: {center: [1.6875, 1.6875], size: [0.125, 0.125], height: 0.75}
  table6: {center: [1.6875, 0.0], size: [0.125, 0.125], height: 0.75}
  table7: {center: [0.0, -1.6875], size: [0.125, 0.125], height: 0.75}
  table4: {center: [-1.6875, -1.6875], size: [0.125, 0.125], height: 0.75}
  table8: {center: [0.0, 1.6875], size: [0.125, 0.125], height: 0.75}
  table5: {center: [-1.6875, 0.0], size: [0.125, 0.125], height: 0.75}
regions:  # on a surface: x_min, x_max, y_min, y_max (m)
  bottom: {surface: table7, box: [-0.0625, 0.0625, -1.75, -1.625]}
  top: {surface: table8, box: [-0.0625, 0.0625, 1.625, 1.75]}
  bottom_right: {surface: table3, box: [1.625, 1.75, -1.75, -1.625]}
  left: {surface: table5, box: [-1.75, -1.625, -0.0625, 0.0625]}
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
      - [0.0625, 0.0625, 0.375, -1.6875, 1.6875, 0.375, 0.0]
  table3:
    boxes:
      - [0.0625, 0.0625, 0.375, 1.6875, -1.6875, 0.375, 0.0]
  table1:
    boxes:
      - [0.0625, 0.0625, 0.375, 1.6875, 1.6875, 0.375, 0.0]
  table6:
    boxes:
      - [0.0625, 0.0625, 0.375, 1.6875, 0.0, 0.375, 0.0]
  table7:
    boxes:
      - [0.0625, 0.0625, 0.375, 0.0, -1.6875, 0.375, 0.0]
  table4:
    boxes:
      - [0.0625, 0.0625, 0.375, -1.6875, -1.6875, 0.375, 0.0]
  table8:
    boxes:
      - [0.0625, 0.0625, 0.375, 0.0, 1.6875, 0.375, 0.0]
  table5:
    boxes:
      - [0.0625, 0.0625, 0.375, -1.6875, 0.0, 0.375, 0.0]
objects:  # movable, on a surface: box [half x, y, z] or cylinder [r, h]; at [x, y, yaw]
  objc: {box: [0.035, 0.035, 0.05], at: [-1.6875, -1.6875, 0.0], surface: table4}
  obja: {box: [0.035, 0.035, 0.05], at: [1.6875, -1.6875, 0.0], surface: table3}
  objb: {box: [0.035, 0.035, 0.05], at: [0.0, -1.6875, 0.0], surface: table7}
  obje: {box: [0.035, 0.035, 0.05], at: [-1.6875, 1.6875, 0.0], surface: table2}
  objd: {box: [0.035, 0.035, 0.05], at: [-1.6875, 0.0, 0.0], surface: table5}
  objg: {box: [0.035, 0.035, 0.05], at: [1.6875, 1.6875, 0.0], surface: table1}
  objf: {box: [0.035, 0.035, 0.05], at: [0.0, 1.6875, 0.0], surface: table8}
goal:
  regions:
    obja: bottom
    objc: left
    obje: top
    objg: bottom_right
seeds: [0]  # the scene is fixed: every seed gives the same one (a run's planner seed seeds the pose generators)
