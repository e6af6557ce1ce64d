# two_tables_1: converted from caelan/pybullet-planning, problems/json/two_tables_1.json (commit d536384; MIT (Copyright (c) 2019 Caelan Garrett))
# by `tampbench import pybullet-planning`. The robot is tampbench's (a holonomic base with two
# Panda arms, side grasps) standing where the file's PR2 stands.
# Approximations:
#   - `floorwalls`: its floor slab left out (the robot stands on z = 0)
domain: tabletop-v0
name: two_tables  # the family's name: a report plots its files against their number of objects
source:
  repository: caelan/pybullet-planning
  path: problems/json/two_tables_1.json
  commit: d536384dca2c890bbbdb5c14f07a3b7580201d8a
  licence: MIT (Copyright (c) 2019 Caelan Garrett)
  sha256: 56fb517a0eb75d102c7a4e348374ac2d001b0002de79663de763c9547048e9d3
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
  red9: {box: [0.035, 0.035, 0.1], at: [2.13652, -0.44419, -1.62981], surface: table1}
  red1: {box: [0.035, 0.035, 0.1], at: [1.98057, 0.06375, 1.51238], surface: table1}
  blue1: {box: [0.035, 0.035, 0.1], at: [2.16381, -0.01729, -1.15425], surface: table1}
  red8: {box: [0.035, 0.035, 0.1], at: [2.2172, 0.26882, 0.22714], surface: table1}
  red4: {box: [0.035, 0.035, 0.1], at: [1.84164, 0.57066, 0.34225], surface: table1}
  red7: {box: [0.035, 0.035, 0.1], at: [1.74913, 0.58467, 2.17456], surface: table1}
  red2: {box: [0.035, 0.035, 0.1], at: [2.13511, -0.24953, 2.4629], surface: table1}
  red10: {box: [0.035, 0.035, 0.1], at: [2.00533, 0.66175, 0.67844], surface: table1}
  red3: {box: [0.035, 0.035, 0.1], at: [1.79695, -0.11438, -0.72333], surface: table1}
  red5: {box: [0.035, 0.035, 0.1], at: [1.98905, -0.32693, -2.9904], surface: table1}
  red6: {box: [0.035, 0.035, 0.1], at: [2.13173, 0.598, -2.19126], surface: table1}
goal:
  regions:
    blue1: table2
seeds: [0]  # the scene is fixed: every seed gives the same one (a run's planner seed seeds the pose generators)
