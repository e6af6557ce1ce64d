# exists_holding_3: converted from caelan/pybullet-planning, problems/json/exists_holding_3.json (commit d536384; MIT (Copyright (c) 2019 Caelan Garrett))
# by `tampbench import pybullet-planning`. The robot is tampbench's (a holonomic base with two
# Panda arms, side grasps) standing where the file's PR2 stands.
# Approximations:
#   - `floorwalls`: its floor slab left out (the robot stands on z = 0)
domain: tabletop-v0
name: exists_holding  # the family's name: a report plots its files against their number of objects
source:
  repository: caelan/pybullet-planning
  path: problems/json/exists_holding_3.json
  commit: d536384dca2c890bbbdb5c14f07a3b7580201d8a
  licence: MIT (Copyright (c) 2019 Caelan Garrett)
  sha256: 0860d97e16906698b09deb795a85636698a7a7be1b6e8e353f87ffa6d915f5eb
approximations:
  - "`floorwalls`: its floor slab left out (the robot stands on z = 0)"
robot_start: [-1, 0.0, 0.0]  # base x, y, yaw (m, m, rad)
surfaces:  # table tops: centre x, y, sides along x and y, top height (m)
  table1: {center: [2, 0.0], size: [0.61, 1.503], height: 0.7679}
  table2: {center: [0.0, -2], size: [1.503, 0.61], height: 0.7679}
  table3: {center: [-2, 0.0], size: [0.61, 1.503], height: 0.7679}
  table4: {center: [0.0, 2], size: [1.503, 0.61], height: 0.7679}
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
  blue1-1: {box: [0.025, 0.025, 0.075], at: [2.26855, 0.57574, 2.70893], surface: table1}
  blue1-2: {box: [0.025, 0.025, 0.075], at: [2.09418, -0.11923, -0.58579], surface: table1}
  blue1-3: {box: [0.025, 0.025, 0.075], at: [2.14702, -0.21589, -1.83343], surface: table1}
  blue2-1: {box: [0.025, 0.025, 0.075], at: [-0.39161, -1.85222, -1.37639], surface: table2}
  blue2-2: {box: [0.025, 0.025, 0.075], at: [-0.38532, -1.9165, 0.1651], surface: table2}
  blue2-3: {box: [0.025, 0.025, 0.075], at: [-0.03662, -2.16113, -2.53742], surface: table2}
  blue3-1: {box: [0.025, 0.025, 0.075], at: [-1.79761, -0.27016, 1.11449], surface: table3}
  blue3-2: {box: [0.025, 0.025, 0.075], at: [-2.03503, -0.40439, 1.47288], surface: table3}
  blue3-3: {box: [0.025, 0.025, 0.075], at: [-1.77367, -0.16775, -0.15288], surface: table3}
  blue4-1: {box: [0.025, 0.025, 0.075], at: [0.03922, 2.08928, 0.23951], surface: table4}
  blue4-2: {box: [0.025, 0.025, 0.075], at: [-0.28488, 1.91841, -3.01917], surface: table4}
  blue4-3: {box: [0.025, 0.025, 0.075], at: [0.14977, 1.88221, 2.35911], surface: table4}
goal:
  regions: {}
  holding: {class: blue, objects: [blue1-1, blue1-2, blue1-3, blue2-1, blue2-2, blue2-3, blue3-1, blue3-2, blue3-3, blue4-1, blue4-2, blue4-3]}  # any one of them
seeds: [0]  # the scene is fixed: every seed gives the same one (a run's planner seed seeds the pose generators)
