# move_several_20: converted from caelan/pybullet-planning, problems/json/move_several_20.json (commit d536384; MIT (Copyright (c) 2019 Caelan Garrett))
# by `tampbench import pybullet-planning`. The robot is tampbench's (a holonomic base with two
# Panda arms, side grasps) standing where the file's PR2 stands.
# Approximations:
#   - `floorwalls`: its floor slab left out (the robot stands on z = 0)
domain: tabletop-v0
name: move_several  # the family's name: a report plots its files against their number of objects
source:
  repository: caelan/pybullet-planning
  path: problems/json/move_several_20.json
  commit: d536384dca2c890bbbdb5c14f07a3b7580201d8a
  licence: MIT (Copyright (c) 2019 Caelan Garrett)
  sha256: b11cf06a049c2dfe35c3e2c2c93bc92d267625ced4170c6692eccea2327f6b63
approximations:
  - "`floorwalls`: its floor slab left out (the robot stands on z = 0)"
robot_start: [-1.5, 0.0, 0.0]  # base x, y, yaw (m, m, rad)
surfaces:  # table tops: centre x, y, sides along x and y, top height (m)
  table1: {center: [0.0, 0.0], size: [0.77904, 0.77904], height: 0.7}
  table2: {center: [1.5, 0.0], size: [0.77904, 0.77904], height: 0.7}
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
      - [0.38952, 0.38952, 0.35, 0.0, 0.0, 0.35, 0.0]
  table2:
    boxes:
      - [0.38952, 0.38952, 0.35, 1.5, 0.0, 0.35, 0.0]
objects:  # movable, on a surface: box [half x, y, z] or cylinder [r, h]; at [x, y, yaw]
  blue: {box: [0.035, 0.035, 0.1], at: [0.0, 0.0, 0.0], surface: table1}
  red10: {box: [0.035, 0.035, 0.1], at: [-0.26282, -0.14065, 0.79859], surface: table1}
  red19: {box: [0.035, 0.035, 0.1], at: [0.23112, -0.2627, 1.28184], surface: table1}
  red5: {box: [0.035, 0.035, 0.1], at: [-0.05985, -0.15203, 0.22164], surface: table1}
  red8: {box: [0.035, 0.035, 0.1], at: [0.08922, 0.28324, 2.60142], surface: table1}
  red6: {box: [0.035, 0.035, 0.1], at: [0.35127, 0.00255, -0.07309], surface: table1}
  red20: {box: [0.035, 0.035, 0.1], at: [-0.06467, -0.27677, -1.25883], surface: table1}
  red3: {box: [0.035, 0.035, 0.1], at: [-0.33033, -0.30028, 0.12735], surface: table1}
  red18: {box: [0.035, 0.035, 0.1], at: [-0.23297, -0.00851, -1.12035], surface: table1}
  red9: {box: [0.035, 0.035, 0.1], at: [0.32813, -0.31379, -0.22262], surface: table1}
  red15: {box: [0.035, 0.035, 0.1], at: [0.24779, -0.15114, -0.81043], surface: table1}
  red14: {box: [0.035, 0.035, 0.1], at: [0.13037, -0.17502, -0.36705], surface: table1}
  red11: {box: [0.035, 0.035, 0.1], at: [-0.1632, -0.25243, 1.23758], surface: table1}
  red12: {box: [0.035, 0.035, 0.1], at: [0.23908, 0.18272, 0.52172], surface: table1}
  red16: {box: [0.035, 0.035, 0.1], at: [-0.11077, 0.15484, 1.15524], surface: table1}
  red1: {box: [0.035, 0.035, 0.1], at: [-0.21467, 0.15538, -1.99162], surface: table1}
  red17: {box: [0.035, 0.035, 0.1], at: [0.33988, 0.19519, -0.95223], surface: table1}
  red2: {box: [0.035, 0.035, 0.1], at: [0.11485, -0.00152, 1.54304], surface: table1}
  red13: {box: [0.035, 0.035, 0.1], at: [-0.32033, 0.32883, -2.31457], surface: table1}
  red7: {box: [0.035, 0.035, 0.1], at: [-0.03239, 0.15495, -0.21962], surface: table1}
  red4: {box: [0.035, 0.035, 0.1], at: [-0.30749, 0.06697, -1.42465], surface: table1}
goal:
  regions:
    blue: table2
seeds: [0]  # the scene is fixed: every seed gives the same one (a run's planner seed seeds the pose generators)
