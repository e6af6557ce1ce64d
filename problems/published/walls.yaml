# walls: converted from caelan/pybullet-planning, problems/json/walls.json (commit d536384; MIT (Copyright (c) 2019 Caelan Garrett))
# by `tampbench import pybullet-planning`. The robot is tampbench's (a holonomic base with two
# Panda arms, side grasps) standing where the file's PR2 stands.
# Approximations:
#   - `floor`: its floor slab left out (the robot stands on z = 0)
#   - `objtarget` narrowed from 10.0 x 10.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `objc2` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `objtarget2` narrowed from 10.0 x 10.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `objg2` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `obja2` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `obja` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `objc` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `objb` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `obje` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `objd` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `objg` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `objf` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `objb2` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `objd2` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `obje2` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `objf2` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - names lowercased (and other characters made `_`) for PDDL
domain: tabletop-v0
name: walls  # the family's name: a report plots its files against their number of objects
source:
  repository: caelan/pybullet-planning
  path: problems/json/walls.json
  commit: d536384dca2c890bbbdb5c14f07a3b7580201d8a
  licence: MIT (Copyright (c) 2019 Caelan Garrett)
  sha256: 30225cb8cfd5732249724e9b23c5984111e8a4bacc7127aeebf539e076aa5cf9
approximations:
  - "`floor`: its floor slab left out (the robot stands on z = 0)"
  - "`objtarget` narrowed from 10.0 x 10.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`objc2` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`objtarget2` narrowed from 10.0 x 10.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`objg2` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`obja2` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`obja` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`objc` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`objb` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`obje` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`objd` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`objg` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`objf` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`objb2` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`objd2` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`obje2` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`objf2` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "names lowercased (and other characters made `_`) for PDDL"
robot_start: [0.0, 0.0, 0.0]  # base x, y, yaw (m, m, rad)
surfaces:  # table tops: centre x, y, sides along x and y, top height (m)
  table2: {center: [-1.375, 1.375], size: [0.5, 0.5], height: 0.75}
  table3: {center: [1.375, -1.375], size: [0.5, 0.5], height: 0.75}
  table1: {center: [1.375, 1.375], size: [0.5, 0.5], height: 0.75}
  table4: {center: [-1.375, -1.375], size: [0.5, 0.5], height: 0.75}
regions:  # on a surface: x_min, x_max, y_min, y_max (m)
  top_right: {surface: table1, box: [1.125, 1.625, 1.125, 1.625]}
  bottom_left: {surface: table4, box: [-1.625, -1.125, -1.625, -1.125]}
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
      - [0.25, 0.25, 0.375, -1.375, 1.375, 0.375, 0.0]
  table3:
    boxes:
      - [0.25, 0.25, 0.375, 1.375, -1.375, 0.375, 0.0]
  table1:
    boxes:
      - [0.25, 0.25, 0.375, 1.375, 1.375, 0.375, 0.0]
  table4:
    boxes:
      - [0.25, 0.25, 0.375, -1.375, -1.375, 0.375, 0.0]
objects:  # movable, on a surface: box [half x, y, z] or cylinder [r, h]; at [x, y, yaw]
  objtarget: {box: [0.035, 0.035, 0.05], at: [1.3125, 1.3125, 0.0], surface: table1}
  objc2: {box: [0.035, 0.035, 0.05], at: [-1.4375, -1.1875, 0.0], surface: table4}
  objtarget2: {box: [0.035, 0.035, 0.05], at: [-1.3125, -1.3125, 0.0], surface: table4}
  objg2: {box: [0.035, 0.035, 0.05], at: [-1.1875, -1.5625, 0.0], surface: table4}
  obja2: {box: [0.035, 0.035, 0.05], at: [-1.1875, -1.1875, 0.0], surface: table4}
  obja: {box: [0.035, 0.035, 0.05], at: [1.1875, 1.1875, 0.0], surface: table1}
  objc: {box: [0.035, 0.035, 0.05], at: [1.4375, 1.1875, 0.0], surface: table1}
  objb: {box: [0.035, 0.035, 0.05], at: [1.3125, 1.1875, 0.0], surface: table1}
  obje: {box: [0.035, 0.035, 0.05], at: [1.1875, 1.3125, 0.0], surface: table1}
  objd: {box: [0.035, 0.035, 0.05], at: [1.5625, 1.1875, 0.0], surface: table1}
  objg: {box: [0.035, 0.035, 0.05], at: [1.1875, 1.5625, 0.0], surface: table1}
  objf: {box: [0.035, 0.035, 0.05], at: [1.1875, 1.4375, 0.0], surface: table1}
  objb2: {box: [0.035, 0.035, 0.05], at: [-1.3125, -1.1875, 0.0], surface: table4}
  objd2: {box: [0.035, 0.035, 0.05], at: [-1.5625, -1.1875, 0.0], surface: table4}
  obje2: {box: [0.035, 0.035, 0.05], at: [-1.1875, -1.3125, 0.0], surface: table4}
  objf2: {box: [0.035, 0.035, 0.05], at: [-1.1875, -1.4375, 0.0], surface: table4}
goal:
  regions:
    objtarget: bottom_left
    objtarget2: top_right
seeds: [0]  # the scene is fixed: every seed gives the same one (a run's planner seed seeds the pose generators)
