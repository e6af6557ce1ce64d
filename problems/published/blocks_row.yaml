# blocks_row: converted from caelan/pybullet-planning, problems/json/blocks_row.json (commit d536384; MIT (Copyright (c) 2019 Caelan Garrett))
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
#   - `objblock2` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `objblock1` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `obj1` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `obj3` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `obj2` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `obj5` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `obj4` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `obj7` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `obj6` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `obj9` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `obj8` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `obj27` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `obj19` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `obj18` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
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
name: blocks_row  # the family's name: a report plots its files against their number of objects
source:
  repository: caelan/pybullet-planning
  path: problems/json/blocks_row.json
  commit: d536384dca2c890bbbdb5c14f07a3b7580201d8a
  licence: MIT (Copyright (c) 2019 Caelan Garrett)
  sha256: 8d11d6debb907bfa3e0fe367ee54f5b0bcc377b664000dca23e6dc3278cc58b8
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
  - "`objblock2` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`objblock1` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`obj1` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`obj3` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`obj2` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`obj5` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`obj4` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`obj7` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`obj6` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`obj9` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`obj8` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`obj27` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`obj19` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`obj18` narrowed from 7.5 x 7.5 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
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
  table2: {center: [-1.625, 0.0], size: [0.25, 0.5], height: 0.75}
  table3: {center: [0.0, -1.6875], size: [3.5, 0.125], height: 0.75}
  table1: {center: [1.625, 0.0], size: [0.25, 0.5], height: 0.75}
regions:  # on a surface: x_min, x_max, y_min, y_max (m)
  goal: {surface: table2, box: [-1.75, -1.5, -0.25, 0.25]}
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
  obst2:
    boxes:
      - [0.125, 0.03125, 0.125, 1.625, -0.1875, 0.875, 0.0]
  obst1:
    boxes:
      - [0.125, 0.03125, 0.125, 1.625, 0.1875, 0.875, 0.0]
  table2:
    boxes:
      - [0.125, 0.25, 0.375, -1.625, 0.0, 0.375, 0.0]
  table3:
    boxes:
      - [1.75, 0.0625, 0.375, 0.0, -1.6875, 0.375, 0.0]
  table1:
    boxes:
      - [0.125, 0.25, 0.375, 1.625, 0.0, 0.375, 0.0]
objects:  # movable, on a surface: box [half x, y, z] or cylinder [r, h]; at [x, y, yaw]
  objtarget: {box: [0.035, 0.035, 0.05], at: [1.6875, 0.0, 0.0], surface: table1}
  obj20: {box: [0.035, 0.035, 0.05], at: [0.6875, -1.6875, 0.0], surface: table3}
  obj21: {box: [0.035, 0.035, 0.05], at: [0.8125, -1.6875, 0.0], surface: table3}
  obj22: {box: [0.035, 0.035, 0.05], at: [0.9375, -1.6875, 0.0], surface: table3}
  obj23: {box: [0.035, 0.035, 0.05], at: [1.0625, -1.6875, 0.0], surface: table3}
  obj24: {box: [0.035, 0.035, 0.05], at: [1.1875, -1.6875, 0.0], surface: table3}
  obj25: {box: [0.035, 0.035, 0.05], at: [1.3125, -1.6875, 0.0], surface: table3}
  obj26: {box: [0.035, 0.035, 0.05], at: [1.4375, -1.6875, 0.0], surface: table3}
  obj28: {box: [0.035, 0.035, 0.05], at: [1.6875, -1.6875, 0.0], surface: table3}
  objblock2: {box: [0.035, 0.035, 0.05], at: [1.5625, -0.0625, 0.0], surface: table1}
  objblock1: {box: [0.035, 0.035, 0.05], at: [1.5625, 0.0625, 0.0], surface: table1}
  obj1: {box: [0.035, 0.035, 0.05], at: [-1.6875, -1.6875, 0.0], surface: table3}
  obj3: {box: [0.035, 0.035, 0.05], at: [-1.4375, -1.6875, 0.0], surface: table3}
  obj2: {box: [0.035, 0.035, 0.05], at: [-1.5625, -1.6875, 0.0], surface: table3}
  obj5: {box: [0.035, 0.035, 0.05], at: [-1.1875, -1.6875, 0.0], surface: table3}
  obj4: {box: [0.035, 0.035, 0.05], at: [-1.3125, -1.6875, 0.0], surface: table3}
  obj7: {box: [0.035, 0.035, 0.05], at: [-0.9375, -1.6875, 0.0], surface: table3}
  obj6: {box: [0.035, 0.035, 0.05], at: [-1.0625, -1.6875, 0.0], surface: table3}
  obj9: {box: [0.035, 0.035, 0.05], at: [-0.6875, -1.6875, 0.0], surface: table3}
  obj8: {box: [0.035, 0.035, 0.05], at: [-0.8125, -1.6875, 0.0], surface: table3}
  obj27: {box: [0.035, 0.035, 0.05], at: [1.5625, -1.6875, 0.0], surface: table3}
  obj19: {box: [0.035, 0.035, 0.05], at: [0.5625, -1.6875, 0.0], surface: table3}
  obj18: {box: [0.035, 0.035, 0.05], at: [0.4375, -1.6875, 0.0], surface: table3}
  obj11: {box: [0.035, 0.035, 0.05], at: [-0.4375, -1.6875, 0.0], surface: table3}
  obj10: {box: [0.035, 0.035, 0.05], at: [-0.5625, -1.6875, 0.0], surface: table3}
  obj13: {box: [0.035, 0.035, 0.05], at: [-0.1875, -1.6875, 0.0], surface: table3}
  obj12: {box: [0.035, 0.035, 0.05], at: [-0.3125, -1.6875, 0.0], surface: table3}
  obj15: {box: [0.035, 0.035, 0.05], at: [0.0625, -1.6875, 0.0], surface: table3}
  obj14: {box: [0.035, 0.035, 0.05], at: [-0.0625, -1.6875, 0.0], surface: table3}
  obj17: {box: [0.035, 0.035, 0.05], at: [0.3125, -1.6875, 0.0], surface: table3}
  obj16: {box: [0.035, 0.035, 0.05], at: [0.1875, -1.6875, 0.0], surface: table3}
goal:
  regions:
    objtarget: goal
seeds: [0]  # the scene is fixed: every seed gives the same one (a run's planner seed seeds the pose generators)
