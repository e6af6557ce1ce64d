# separate_2: converted from caelan/pybullet-planning, problems/json/separate_2.json (commit d536384; MIT (Copyright (c) 2019 Caelan Garrett))
# by `tampbench import pybullet-planning`. The robot is tampbench's (a holonomic base with two
# Panda arms, side grasps) standing where the file's PR2 stands.
# Approximations:
#   - `floorwalls`: its floor slab left out (the robot stands on z = 0)
domain: tabletop-v0
name: separate  # the family's name: a report plots its files against their number of objects
source:
  repository: caelan/pybullet-planning
  path: problems/json/separate_2.json
  commit: d536384dca2c890bbbdb5c14f07a3b7580201d8a
  licence: MIT (Copyright (c) 2019 Caelan Garrett)
  sha256: dd0c0c63c4e3ea3c394f59b0a714b58cea09ddb8a3580c75f913ce38e37cae44
approximations:
  - "`floorwalls`: its floor slab left out (the robot stands on z = 0)"
robot_start: [0.0, 0.0, 0.0]  # base x, y, yaw (m, m, rad)
surfaces:  # table tops: centre x, y, sides along x and y, top height (m)
  table1: {center: [1.75, 0.0], size: [0.61, 1.503], height: 0.7679}
  table2: {center: [0.0, -1.75], size: [1.503, 0.61], height: 0.7679}
  table3: {center: [-1.75, 0.0], size: [0.61, 1.503], height: 0.7679}
  table4: {center: [0.0, 1.75], size: [1.503, 0.61], height: 0.7679}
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
      - [0.305, 0.7515, 0.02, 1.75, 0.0, 0.7479, 0.0]
    cylinders:
      - [0.02, 0.75, 1.5, 0.7, 0.3729, 1.5708]
      - [0.02, 0.75, 1.5, -0.7, 0.3729, 1.5708]
      - [0.02, 0.75, 2, 0.7, 0.3729, 1.5708]
      - [0.02, 0.75, 2, -0.7, 0.3729, 1.5708]
  table2:
    boxes:
      - [0.7515, 0.305, 0.02, 0.0, -1.75, 0.7479, 0.0]
    cylinders:
      - [0.02, 0.75, 0.7, -1.5, 0.3729, 0.0]
      - [0.02, 0.75, -0.7, -1.5, 0.3729, 0.0]
      - [0.02, 0.75, 0.7, -2, 0.3729, 0.0]
      - [0.02, 0.75, -0.7, -2, 0.3729, 0.0]
  table3:
    boxes:
      - [0.305, 0.7515, 0.02, -1.75, 0.0, 0.7479, 0.0]
    cylinders:
      - [0.02, 0.75, -2, 0.7, 0.3729, 1.5708]
      - [0.02, 0.75, -2, -0.7, 0.3729, 1.5708]
      - [0.02, 0.75, -1.5, 0.7, 0.3729, 1.5708]
      - [0.02, 0.75, -1.5, -0.7, 0.3729, 1.5708]
  table4:
    boxes:
      - [0.7515, 0.305, 0.02, 0.0, 1.75, 0.7479, 0.0]
    cylinders:
      - [0.02, 0.75, 0.7, 2, 0.3729, 0.0]
      - [0.02, 0.75, -0.7, 2, 0.3729, 0.0]
      - [0.02, 0.75, 0.7, 1.5, 0.3729, 0.0]
      - [0.02, 0.75, -0.7, 1.5, 0.3729, 0.0]
objects:  # movable, on a surface: box [half x, y, z] or cylinder [r, h]; at [x, y, yaw]
  red3: {box: [0.035, 0.035, 0.1], at: [0.24097, 1.67876, -1.45606], surface: table4}
  red4: {box: [0.035, 0.035, 0.1], at: [-0.32056, -1.60478, 1.34054], surface: table2}
  green1: {box: [0.035, 0.035, 0.1], at: [0.43768, -1.50344, 1.77045], surface: table2}
  green2: {box: [0.035, 0.035, 0.1], at: [0.14357, 1.98696, -1.133], surface: table4}
  red1: {box: [0.035, 0.035, 0.1], at: [-0.44052, -1.56175, 2.48683], surface: table2}
  red2: {box: [0.035, 0.035, 0.1], at: [-0.36603, 1.71592, 1.14991], surface: table4}
  blue2: {box: [0.035, 0.035, 0.1], at: [-0.55948, 1.77617, 1.24595], surface: table4}
  blue1: {box: [0.035, 0.035, 0.1], at: [-0.24888, 1.64295, -2.87438], surface: table4}
goal:
  regions:
    blue1: table3
    blue2: table3
    green1: table1
    green2: table1
seeds: [0]  # the scene is fixed: every seed gives the same one (a run's planner seed seeds the pose generators)
