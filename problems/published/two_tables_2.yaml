# two_tables_2: converted from caelan/pybullet-planning, problems/json/two_tables_2.json (commit d536384; MIT (Copyright (c) 2019 Caelan Garrett))
# by `tampbench import pybullet-planning`. The robot is tampbench's (a holonomic base with two
# Panda arms, side grasps) standing where the file's PR2 stands.
# Approximations:
#   - `floorwalls`: its floor slab left out (the robot stands on z = 0)
domain: tabletop-v0
name: two_tables  # the family's name: a report plots its files against their number of objects
source:
  repository: caelan/pybullet-planning
  path: problems/json/two_tables_2.json
  commit: d536384dca2c890bbbdb5c14f07a3b7580201d8a
  licence: MIT (Copyright (c) 2019 Caelan Garrett)
  sha256: 7f14432dd81f07c8fd13da9491f959620954efb82f049da18c54059b96050f64
approximations:
  - "`floorwalls`: its floor slab left out (the robot stands on z = 0)"
robot_start: [-1.25, 0.0, 0.0]  # base x, y, yaw (m, m, rad)
surfaces:  # table tops: centre x, y, sides along x and y, top height (m)
  table1: {center: [2, 0.0], size: [0.61, 1.503], height: 0.7679}
  table2: {center: [-2, 0.0], size: [0.61, 1.503], height: 0.7679}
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
      - [0.305, 0.7515, 0.02, 2, 0.0, 0.7479, 0.0]
    cylinders:
      - [0.02, 0.75, 1.75, 0.7, 0.3729, 1.5708]
      - [0.02, 0.75, 1.75, -0.7, 0.3729, 1.5708]
      - [0.02, 0.75, 2.25, 0.7, 0.3729, 1.5708]
      - [0.02, 0.75, 2.25, -0.7, 0.3729, 1.5708]
  table2:
    boxes:
      - [0.305, 0.7515, 0.02, -2, 0.0, 0.7479, 0.0]
    cylinders:
      - [0.02, 0.75, -2.25, 0.7, 0.3729, 1.5708]
      - [0.02, 0.75, -2.25, -0.7, 0.3729, 1.5708]
      - [0.02, 0.75, -1.75, 0.7, 0.3729, 1.5708]
      - [0.02, 0.75, -1.75, -0.7, 0.3729, 1.5708]
objects:  # movable, on a surface: box [half x, y, z] or cylinder [r, h]; at [x, y, yaw]
  red10: {box: [0.035, 0.035, 0.1], at: [1.76359, -0.16901, -2.27189], surface: table1}
  red11: {box: [0.035, 0.035, 0.1], at: [2.09842, 0.65671, 2.65621], surface: table1}
  red3: {box: [0.035, 0.035, 0.1], at: [1.9897, 0.11481, -1.47109], surface: table1}
  red6: {box: [0.035, 0.035, 0.1], at: [1.78328, -0.35867, 2.64026], surface: table1}
  red9: {box: [0.035, 0.035, 0.1], at: [1.89321, 0.57113, -0.47019], surface: table1}
  red20: {box: [0.035, 0.035, 0.1], at: [2.22953, -0.09839, -2.8342], surface: table1}
  red19: {box: [0.035, 0.035, 0.1], at: [1.85542, 0.22452, -0.91319], surface: table1}
  red18: {box: [0.035, 0.035, 0.1], at: [1.96454, -0.34431, 2.00092], surface: table1}
  red7: {box: [0.035, 0.035, 0.1], at: [2.19046, 0.23129, 2.97851], surface: table1}
  red2: {box: [0.035, 0.035, 0.1], at: [2.12783, 0.13545, -2.16201], surface: table1}
  red4: {box: [0.035, 0.035, 0.1], at: [1.99233, -0.67812, -2.48464], surface: table1}
  red16: {box: [0.035, 0.035, 0.1], at: [2.21809, -0.19229, 1.50577], surface: table1}
  red5: {box: [0.035, 0.035, 0.1], at: [2.18191, 0.4263, 0.9253], surface: table1}
  blue1: {box: [0.035, 0.035, 0.1], at: [2.1177, 0.53887, 0.89586], surface: table1}
  red14: {box: [0.035, 0.035, 0.1], at: [1.89399, 0.01157, 0.00297], surface: table1}
  red17: {box: [0.035, 0.035, 0.1], at: [2.10773, -0.54092, 2.89821], surface: table1}
  red12: {box: [0.035, 0.035, 0.1], at: [1.79548, -0.05268, -2.04333], surface: table1}
  red8: {box: [0.035, 0.035, 0.1], at: [1.98636, -0.12253, -0.70575], surface: table1}
  red15: {box: [0.035, 0.035, 0.1], at: [1.87868, -0.47906, -1.80818], surface: table1}
  red1: {box: [0.035, 0.035, 0.1], at: [2.11702, -0.34529, 1.96604], surface: table1}
  red13: {box: [0.035, 0.035, 0.1], at: [1.80681, 0.06723, 0.44141], surface: table1}
goal:
  regions:
    blue1: table2
seeds: [0]  # the scene is fixed: every seed gives the same one (a run's planner seed seeds the pose generators)
