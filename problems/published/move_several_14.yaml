# move_several_14: converted from caelan/pybullet-planning, problems/json/move_several_14.json (commit d536384; MIT (Copyright (c) 2019 Caelan Garrett))
# by `tampbench import pybullet-planning`. The robot is tampbench's (a holonomic base with two
# Panda arms, side grasps) standing where the file's PR2 stands.
# Approximations:
#   - `floorwalls`: its floor slab left out (the robot stands on z = 0)
domain: tabletop-v0
name: move_several  # the family's name: a report plots its files against their number of objects
source:
  repository: caelan/pybullet-planning
  path: problems/json/move_several_14.json
  commit: d536384dca2c890bbbdb5c14f07a3b7580201d8a
  licence: MIT (Copyright (c) 2019 Caelan Garrett)
  sha256: dd09eac0bc562ac920ba2bdf70a9d7fef9cc80f2b73ed89078815ccb6749c279
approximations:
  - "`floorwalls`: its floor slab left out (the robot stands on z = 0)"
robot_start: [-1.5, 0.0, 0.0]  # base x, y, yaw (m, m, rad)
surfaces:  # table tops: centre x, y, sides along x and y, top height (m)
  table1: {center: [0.0, 0.0], size: [0.65841, 0.65841], height: 0.7}
  table2: {center: [1.5, 0.0], size: [0.65841, 0.65841], height: 0.7}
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
      - [0.3292, 0.3292, 0.35, 0.0, 0.0, 0.35, 0.0]
  table2:
    boxes:
      - [0.3292, 0.3292, 0.35, 1.5, 0.0, 0.35, 0.0]
objects:  # movable, on a surface: box [half x, y, z] or cylinder [r, h]; at [x, y, yaw]
  blue: {box: [0.035, 0.035, 0.1], at: [0.0, 0.0, 0.0], surface: table1}
  red7: {box: [0.035, 0.035, 0.1], at: [-0.26696, 0.24363, 1.8322], surface: table1}
  red1: {box: [0.035, 0.035, 0.1], at: [0.07011, -0.17389, 0.72342], surface: table1}
  red9: {box: [0.035, 0.035, 0.1], at: [-0.1012, -0.23692, 2.72342], surface: table1}
  red2: {box: [0.035, 0.035, 0.1], at: [-0.22359, -0.07784, -3.06506], surface: table1}
  red5: {box: [0.035, 0.035, 0.1], at: [0.15444, -0.23386, -2.74886], surface: table1}
  red11: {box: [0.035, 0.035, 0.1], at: [-0.03562, 0.0775, 3.10495], surface: table1}
  red8: {box: [0.035, 0.035, 0.1], at: [-0.11319, -0.07865, -1.02699], surface: table1}
  red10: {box: [0.035, 0.035, 0.1], at: [0.21003, 0.02035, -0.28181], surface: table1}
  red4: {box: [0.035, 0.035, 0.1], at: [0.02471, 0.1722, -2.16906], surface: table1}
  red12: {box: [0.035, 0.035, 0.1], at: [-0.22436, 0.14207, 2.92587], surface: table1}
  red3: {box: [0.035, 0.035, 0.1], at: [0.21106, -0.08977, -1.52777], surface: table1}
  red6: {box: [0.035, 0.035, 0.1], at: [0.19596, 0.26715, -1.22143], surface: table1}
  red14: {box: [0.035, 0.035, 0.1], at: [0.18102, 0.10871, 1.4219], surface: table1}
  red13: {box: [0.035, 0.035, 0.1], at: [-0.12676, 0.06007, -1.21405], surface: table1}
goal:
  regions:
    blue: table2
seeds: [0]  # the scene is fixed: every seed gives the same one (a run's planner seed seeds the pose generators)
