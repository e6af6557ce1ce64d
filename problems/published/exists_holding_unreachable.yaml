# exists_holding_unreachable: converted from caelan/pybullet-planning, problems/json/exists_holding_unreachable.json (commit d536384; MIT (Copyright (c) 2019 Caelan Garrett))
# by `tampbench import pybullet-planning`. The robot is tampbench's (a holonomic base with two
# Panda arms, side grasps) standing where the file's PR2 stands.
# Approximations:
#   - `floorwalls`: its floor slab left out (the robot stands on z = 0)
domain: tabletop-v0
name: exists_holding_unreachable  # the family's name: a report plots its files against their number of objects
source:
  repository: caelan/pybullet-planning
  path: problems/json/exists_holding_unreachable.json
  commit: d536384dca2c890bbbdb5c14f07a3b7580201d8a
  licence: MIT (Copyright (c) 2019 Caelan Garrett)
  sha256: ec95435e9750d4ffbd73255d4a8f9933564a30fa40a19adfea4a5266cf0803c3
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
  obst1:
    boxes:
      - [0.125, 0.025, 0.125, -2, 0.1, 0.8939, 0.0]
  obst2:
    boxes:
      - [0.125, 0.025, 0.125, -2, -0.1, 0.8939, 0.0]
  obst3:
    boxes:
      - [0.025, 0.075, 0.125, -2.1, 0.0, 0.8939, 0.0]
  obst4:
    boxes:
      - [0.025, 0.075, 0.125, -1.9, 0.0, 0.8939, 0.0]
objects:  # movable, on a surface: box [half x, y, z] or cylinder [r, h]; at [x, y, yaw]
  green1: {box: [0.025, 0.025, 0.075], at: [2, 0.0, 0.0], surface: table1}
  green2: {box: [0.025, 0.025, 0.075], at: [0.0, -2.25, 0.0], surface: table2}
  green3: {box: [0.025, 0.025, 0.075], at: [-2, 0.0, 0.0], surface: table3}
  green4: {box: [0.025, 0.025, 0.075], at: [0.0, 1.75, 0.0], surface: table4}
goal:
  regions: {}
  holding: {class: green, objects: [green1, green2, green3, green4]}  # any one of them
seeds: [0]  # the scene is fixed: every seed gives the same one (a run's planner seed seeds the pose generators)
