# exists_holding_2: converted from caelan/pybullet-planning, problems/json/exists_holding_2.json (commit d536384; MIT (Copyright (c) 2019 Caelan Garrett))
# by `tampbench import pybullet-planning`. The robot is tampbench's (a holonomic base with two
# Panda arms, side grasps) standing where the file's PR2 stands.
# Approximations:
#   - `floorwalls`: its floor slab left out (the robot stands on z = 0)
domain: tabletop-v0
name: exists_holding  # the family's name: a report plots its files against their number of objects
source:
  repository: caelan/pybullet-planning
  path: problems/json/exists_holding_2.json
  commit: d536384dca2c890bbbdb5c14f07a3b7580201d8a
  licence: MIT (Copyright (c) 2019 Caelan Garrett)
  sha256: 13b042b0ae8bcf6b345bbf34f6d707e58486522dcaed8883b61e0be6c409e773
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
  blue1-1: {box: [0.025, 0.025, 0.075], at: [2.25368, 0.2373, -0.23726], surface: table1}
  blue1-2: {box: [0.025, 0.025, 0.075], at: [1.77447, 0.16635, 0.49916], surface: table1}
  blue2-1: {box: [0.025, 0.025, 0.075], at: [-0.3906, -1.72559, 0.07932], surface: table2}
  blue2-2: {box: [0.025, 0.025, 0.075], at: [0.54039, -1.88902, 2.85864], surface: table2}
  blue3-1: {box: [0.025, 0.025, 0.075], at: [-2.06758, -0.32034, -0.49166], surface: table3}
  blue3-2: {box: [0.025, 0.025, 0.075], at: [-1.92876, -0.36414, 0.32188], surface: table3}
  blue4-1: {box: [0.025, 0.025, 0.075], at: [-0.58601, 2.06769, 0.8773], surface: table4}
  blue4-2: {box: [0.025, 0.025, 0.075], at: [0.54151, 2.26454, -3.0744], surface: table4}
goal:
  regions: {}
  holding: {class: blue, objects: [blue1-1, blue1-2, blue2-1, blue2-2, blue3-1, blue3-2, blue4-1, blue4-2]}  # any one of them
seeds: [0]  # the scene is fixed: every seed gives the same one (a run's planner seed seeds the pose generators)
