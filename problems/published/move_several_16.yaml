# move_several_16: converted from caelan/pybullet-planning, problems/json/move_several_16.json (commit d536384; MIT (Copyright (c) 2019 Caelan Garrett))
# by `tampbench import pybullet-planning`. The robot is tampbench's (a holonomic base with two
# Panda arms, side grasps) standing where the file's PR2 stands.
# Approximations:
#   - `floorwalls`: its floor slab left out (the robot stands on z = 0)
domain: tabletop-v0
name: move_several  # the family's name: a report plots its files against their number of objects
source:
  repository: caelan/pybullet-planning
  path: problems/json/move_several_16.json
  commit: d536384dca2c890bbbdb5c14f07a3b7580201d8a
  licence: MIT (Copyright (c) 2019 Caelan Garrett)
  sha256: 77f59845445467ebb69663f735e3bd6efebf955da13a8e6a8470d761cd6876eb
approximations:
  - "`floorwalls`: its floor slab left out (the robot stands on z = 0)"
robot_start: [-1.5, 0.0, 0.0]  # base x, y, yaw (m, m, rad)
surfaces:  # table tops: centre x, y, sides along x and y, top height (m)
  table1: {center: [0.0, 0.0], size: [0.70093, 0.70093], height: 0.7}
  table2: {center: [1.5, 0.0], size: [0.70093, 0.70093], height: 0.7}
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
      - [0.35046, 0.35046, 0.35, 0.0, 0.0, 0.35, 0.0]
  table2:
    boxes:
      - [0.35046, 0.35046, 0.35, 1.5, 0.0, 0.35, 0.0]
objects:  # movable, on a surface: box [half x, y, z] or cylinder [r, h]; at [x, y, yaw]
  blue: {box: [0.035, 0.035, 0.1], at: [0.0, 0.0, 0.0], surface: table1}
  red10: {box: [0.035, 0.035, 0.1], at: [-0.1561, -0.1714, -2.55234], surface: table1}
  red1: {box: [0.035, 0.035, 0.1], at: [0.06528, 0.10393, -0.45516], surface: table1}
  red7: {box: [0.035, 0.035, 0.1], at: [0.1575, -0.27576, -1.68457], surface: table1}
  red12: {box: [0.035, 0.035, 0.1], at: [0.00025, 0.23281, -0.8967], surface: table1}
  red6: {box: [0.035, 0.035, 0.1], at: [-0.25287, 0.08609, -1.10783], surface: table1}
  red3: {box: [0.035, 0.035, 0.1], at: [0.04092, -0.15346, -0.4841], surface: table1}
  red2: {box: [0.035, 0.035, 0.1], at: [-0.3017, 0.00393, -1.35209], surface: table1}
  red16: {box: [0.035, 0.035, 0.1], at: [0.09727, -0.05871, 2.03338], surface: table1}
  red4: {box: [0.035, 0.035, 0.1], at: [0.23409, 0.01855, -0.54187], surface: table1}
  red14: {box: [0.035, 0.035, 0.1], at: [-0.15429, 0.13893, 2.11266], surface: table1}
  red5: {box: [0.035, 0.035, 0.1], at: [-0.22888, -0.25003, -2.45584], surface: table1}
  red13: {box: [0.035, 0.035, 0.1], at: [0.14566, 0.27862, -2.94712], surface: table1}
  red8: {box: [0.035, 0.035, 0.1], at: [-0.28586, -0.09426, -2.32445], surface: table1}
  red11: {box: [0.035, 0.035, 0.1], at: [-0.11306, -0.26068, -2.56445], surface: table1}
  red9: {box: [0.035, 0.035, 0.1], at: [0.26422, -0.27593, 2.60179], surface: table1}
  red15: {box: [0.035, 0.035, 0.1], at: [0.11332, 0.185, -2.58973], surface: table1}
goal:
  regions:
    blue: table2
seeds: [0]  # the scene is fixed: every seed gives the same one (a run's planner seed seeds the pose generators)
