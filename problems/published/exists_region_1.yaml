# exists_region_1: converted from caelan/pybullet-planning, problems/json/exists_region_1.json (commit d536384; MIT (Copyright (c) 2019 Caelan Garrett))
# by `tampbench import pybullet-planning`. The robot is tampbench's (a holonomic base with two
# Panda arms, side grasps) standing where the file's PR2 stands.
# Approximations:
#   - `floorwalls`: its floor slab left out (the robot stands on z = 0)
domain: tabletop-v0
name: exists_region  # the family's name: a report plots its files against their number of objects
source:
  repository: caelan/pybullet-planning
  path: problems/json/exists_region_1.json
  commit: d536384dca2c890bbbdb5c14f07a3b7580201d8a
  licence: MIT (Copyright (c) 2019 Caelan Garrett)
  sha256: aea2cef3433d0adc874938b05dbc016824670f07437073251a57061437e1ba2b
approximations:
  - "`floorwalls`: its floor slab left out (the robot stands on z = 0)"
robot_start: [-0.5, 0.0, 0.0]  # base x, y, yaw (m, m, rad)
surfaces:  # table tops: centre x, y, sides along x and y, top height (m)
  table1: {center: [2, 0.0], size: [0.61, 1.503], height: 0.7679}
  table2: {center: [0.0, -2], size: [1.503, 0.61], height: 0.7679}
  table3: {center: [-2, 0.0], size: [0.61, 1.503], height: 0.7679}
  table4: {center: [0.0, 2], size: [1.503, 0.61], height: 0.7679}
regions:  # on a surface: x_min, x_max, y_min, y_max (m)
  blue_goal: {surface: table1, box: [1.939, 2.061, -0.07515, 0.07515]}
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
      - [0.7515, 0.305, 0.02, 0.0, -2, 0.7479, 0.0]
    cylinders:
      - [0.02, 0.75, 0.7, -1.75, 0.3729, 0.0]
      - [0.02, 0.75, -0.7, -1.75, 0.3729, 0.0]
      - [0.02, 0.75, 0.7, -2.25, 0.3729, 0.0]
      - [0.02, 0.75, -0.7, -2.25, 0.3729, 0.0]
  table3:
    boxes:
      - [0.305, 0.7515, 0.02, -2, 0.0, 0.7479, 0.0]
    cylinders:
      - [0.02, 0.75, -2.25, 0.7, 0.3729, 1.5708]
      - [0.02, 0.75, -2.25, -0.7, 0.3729, 1.5708]
      - [0.02, 0.75, -1.75, 0.7, 0.3729, 1.5708]
      - [0.02, 0.75, -1.75, -0.7, 0.3729, 1.5708]
  table4:
    boxes:
      - [0.7515, 0.305, 0.02, 0.0, 2, 0.7479, 0.0]
    cylinders:
      - [0.02, 0.75, 0.7, 2.25, 0.3729, 0.0]
      - [0.02, 0.75, -0.7, 2.25, 0.3729, 0.0]
      - [0.02, 0.75, 0.7, 1.75, 0.3729, 0.0]
      - [0.02, 0.75, -0.7, 1.75, 0.3729, 0.0]
objects:  # movable, on a surface: box [half x, y, z] or cylinder [r, h]; at [x, y, yaw]
  blue1-1: {box: [0.025, 0.025, 0.075], at: [1.92901, -0.22436, 1.01779], surface: table1}
  blue2-1: {box: [0.025, 0.025, 0.075], at: [0.59851, -2.27415, 1.33037], surface: table2}
  blue3-1: {box: [0.025, 0.025, 0.075], at: [-2.12572, 0.05752, -1.82851], surface: table3}
  blue4-1: {box: [0.025, 0.025, 0.075], at: [0.2733, 1.74769, 1.53533], surface: table4}
goal:
  regions: {}
  class_regions:  # any one object of the class in the region
    blue: {region: blue_goal, objects: [blue1-1, blue2-1, blue3-1, blue4-1]}
seeds: [0]  # the scene is fixed: every seed gives the same one (a run's planner seed seeds the pose generators)
