# table: converted from caelan/pybullet-planning, problems/json/table.json (commit d536384; MIT (Copyright (c) 2019 Caelan Garrett))
# by `tampbench import pybullet-planning`. The robot is tampbench's (a holonomic base with two
# Panda arms, side grasps) standing where the file's PR2 stands.
# Approximations:
#   - `floor`: its floor slab left out (the robot stands on z = 0)
#   - `objtarget` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `obj20` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `obj21` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `obj22` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `obj23` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `obj24` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `obj25` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `obj26` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `obj28` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `obj29` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `obj40` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `obj41` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `obj1` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `obj37` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `obj3` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `obj2` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `obj5` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `obj4` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `obj7` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `obj6` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `obj9` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `obj8` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `obj35` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `obj34` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `obj33` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `obj32` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `obj31` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `obj30` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `obj27` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `obj39` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `obj38` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `obj19` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `obj18` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `obj36` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `obj11` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `obj10` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `obj13` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `obj12` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `obj15` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `obj14` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `obj17` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `obj16` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - names lowercased (and other characters made `_`) for PDDL
domain: tabletop-v0
name: table  # the family's name: a report plots its files against their number of objects
source:
  repository: caelan/pybullet-planning
  path: problems/json/table.json
  commit: d536384dca2c890bbbdb5c14f07a3b7580201d8a
  licence: MIT (Copyright (c) 2019 Caelan Garrett)
  sha256: e1ec0fa765366f617f85eda7be3a57028ce88ee692911c3a16a70f7ae0b217b0
approximations:
  - "`floor`: its floor slab left out (the robot stands on z = 0)"
  - "`objtarget` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`obj20` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`obj21` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`obj22` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`obj23` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`obj24` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`obj25` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`obj26` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`obj28` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`obj29` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`obj40` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`obj41` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`obj1` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`obj37` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`obj3` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`obj2` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`obj5` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`obj4` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`obj7` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`obj6` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`obj9` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`obj8` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`obj35` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`obj34` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`obj33` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`obj32` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`obj31` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`obj30` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`obj27` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`obj39` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`obj38` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`obj19` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`obj18` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`obj36` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`obj11` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`obj10` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`obj13` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`obj12` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`obj15` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`obj14` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`obj17` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`obj16` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "names lowercased (and other characters made `_`) for PDDL"
robot_start: [0.0, 0.0, 0.0]  # base x, y, yaw (m, m, rad)
surfaces:  # table tops: centre x, y, sides along x and y, top height (m)
  table2: {center: [1.1875, -1.3125], size: [0.75, 0.75], height: 0.6}
  table1: {center: [1.09375, 0.23438], size: [0.9375, 0.78125], height: 0.75}
regions:  # on a surface: x_min, x_max, y_min, y_max (m)
  small: {surface: table2, box: [0.8125, 1.5625, -1.6875, -0.9375]}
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
      - [0.375, 0.375, 0.3, 1.1875, -1.3125, 0.3, 0.0]
  cabinet1:
    boxes:
      - [0.625, 0.1875, 0.625, -1.32808, -1.11261, 0.625, 1.9635]
  cabinet2:
    boxes:
      - [0.625, 0.1875, 0.625, -1.32808, 1.11261, 0.625, -1.9635]
  table1:
    boxes:
      - [0.46875, 0.39062, 0.375, 1.09375, 0.23438, 0.375, 0.0]
objects:  # movable, on a surface: box [half x, y, z] or cylinder [r, h]; at [x, y, yaw]
  objtarget: {box: [0.035, 0.035, 0.05], at: [1.09375, 0.3125, 0.0], surface: table1}
  obj20: {box: [0.035, 0.035, 0.05], at: [1.09375, 0.0625, 0.0], surface: table1}
  obj21: {box: [0.035, 0.035, 0.05], at: [1.09375, 0.1875, 0.0], surface: table1}
  obj22: {box: [0.035, 0.035, 0.05], at: [1.09375, 0.4375, 0.0], surface: table1}
  obj23: {box: [0.035, 0.035, 0.05], at: [1.09375, 0.5625, 0.0], surface: table1}
  obj24: {box: [0.035, 0.035, 0.05], at: [1.21875, -0.0625, 0.0], surface: table1}
  obj25: {box: [0.035, 0.035, 0.05], at: [1.21875, 0.0625, 0.0], surface: table1}
  obj26: {box: [0.035, 0.035, 0.05], at: [1.21875, 0.1875, 0.0], surface: table1}
  obj28: {box: [0.035, 0.035, 0.05], at: [1.21875, 0.4375, 0.0], surface: table1}
  obj29: {box: [0.035, 0.035, 0.05], at: [1.21875, 0.5625, 0.0], surface: table1}
  obj40: {box: [0.035, 0.035, 0.05], at: [1.46875, 0.4375, 0.0], surface: table1}
  obj41: {box: [0.035, 0.035, 0.05], at: [1.46875, 0.5625, 0.0], surface: table1}
  obj1: {box: [0.035, 0.035, 0.05], at: [0.71875, -0.0625, 0.0], surface: table1}
  obj37: {box: [0.035, 0.035, 0.05], at: [1.46875, 0.0625, 0.0], surface: table1}
  obj3: {box: [0.035, 0.035, 0.05], at: [0.71875, 0.1875, 0.0], surface: table1}
  obj2: {box: [0.035, 0.035, 0.05], at: [0.71875, 0.0625, 0.0], surface: table1}
  obj5: {box: [0.035, 0.035, 0.05], at: [0.71875, 0.4375, 0.0], surface: table1}
  obj4: {box: [0.035, 0.035, 0.05], at: [0.71875, 0.3125, 0.0], surface: table1}
  obj7: {box: [0.035, 0.035, 0.05], at: [0.84375, -0.0625, 0.0], surface: table1}
  obj6: {box: [0.035, 0.035, 0.05], at: [0.71875, 0.5625, 0.0], surface: table1}
  obj9: {box: [0.035, 0.035, 0.05], at: [0.84375, 0.1875, 0.0], surface: table1}
  obj8: {box: [0.035, 0.035, 0.05], at: [0.84375, 0.0625, 0.0], surface: table1}
  obj35: {box: [0.035, 0.035, 0.05], at: [1.34375, 0.5625, 0.0], surface: table1}
  obj34: {box: [0.035, 0.035, 0.05], at: [1.34375, 0.4375, 0.0], surface: table1}
  obj33: {box: [0.035, 0.035, 0.05], at: [1.34375, 0.3125, 0.0], surface: table1}
  obj32: {box: [0.035, 0.035, 0.05], at: [1.34375, 0.1875, 0.0], surface: table1}
  obj31: {box: [0.035, 0.035, 0.05], at: [1.34375, 0.0625, 0.0], surface: table1}
  obj30: {box: [0.035, 0.035, 0.05], at: [1.34375, -0.0625, 0.0], surface: table1}
  obj27: {box: [0.035, 0.035, 0.05], at: [1.21875, 0.3125, 0.0], surface: table1}
  obj39: {box: [0.035, 0.035, 0.05], at: [1.46875, 0.3125, 0.0], surface: table1}
  obj38: {box: [0.035, 0.035, 0.05], at: [1.46875, 0.1875, 0.0], surface: table1}
  obj19: {box: [0.035, 0.035, 0.05], at: [1.09375, -0.0625, 0.0], surface: table1}
  obj18: {box: [0.035, 0.035, 0.05], at: [0.96875, 0.5625, 0.0], surface: table1}
  obj36: {box: [0.035, 0.035, 0.05], at: [1.46875, -0.0625, 0.0], surface: table1}
  obj11: {box: [0.035, 0.035, 0.05], at: [0.84375, 0.4375, 0.0], surface: table1}
  obj10: {box: [0.035, 0.035, 0.05], at: [0.84375, 0.3125, 0.0], surface: table1}
  obj13: {box: [0.035, 0.035, 0.05], at: [0.96875, -0.0625, 0.0], surface: table1}
  obj12: {box: [0.035, 0.035, 0.05], at: [0.84375, 0.5625, 0.0], surface: table1}
  obj15: {box: [0.035, 0.035, 0.05], at: [0.96875, 0.1875, 0.0], surface: table1}
  obj14: {box: [0.035, 0.035, 0.05], at: [0.96875, 0.0625, 0.0], surface: table1}
  obj17: {box: [0.035, 0.035, 0.05], at: [0.96875, 0.4375, 0.0], surface: table1}
  obj16: {box: [0.035, 0.035, 0.05], at: [0.96875, 0.3125, 0.0], surface: table1}
goal:
  regions:
    objtarget: small
seeds: [0]  # the scene is fixed: every seed gives the same one (a run's planner seed seeds the pose generators)
