# disconnected: converted from caelan/pybullet-planning, problems/json/disconnected.json (commit d536384; MIT (Copyright (c) 2019 Caelan Garrett))
# by `tampbench import pybullet-planning`. The robot is tampbench's (a holonomic base with two
# Panda arms, side grasps) standing where the file's PR2 stands.
# Approximations:
#   - `floorwalls`: its floor slab left out (the robot stands on z = 0)
domain: tabletop-v0
name: disconnected  # the family's name: a report plots its files against their number of objects
source:
  repository: caelan/pybullet-planning
  path: problems/json/disconnected.json
  commit: d536384dca2c890bbbdb5c14f07a3b7580201d8a
  licence: MIT (Copyright (c) 2019 Caelan Garrett)
  sha256: 1fa6df2221c11872ececb8516da7af3ba67d179a90eab2fe1d94c8669a23411a
approximations:
  - "`floorwalls`: its floor slab left out (the robot stands on z = 0)"
robot_start: [-1.25, 0.0, 0.0]  # base x, y, yaw (m, m, rad)
surfaces:  # table tops: centre x, y, sides along x and y, top height (m)
  table1: {center: [0.0, 1.75], size: [0.61, 1.503], height: 0.7679}
  table2: {center: [0.0, 0.0], size: [0.61, 1.503], height: 0.7679}
  table3: {center: [0.0, -1.75], size: [0.61, 1.503], height: 0.7679}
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
      - [0.305, 0.7515, 0.02, 0.0, 1.75, 0.7479, 0.0]
    cylinders:
      - [0.02, 0.75, -0.25, 2.45, 0.3729, 1.5708]
      - [0.02, 0.75, -0.25, 1.05, 0.3729, 1.5708]
      - [0.02, 0.75, 0.25, 2.45, 0.3729, 1.5708]
      - [0.02, 0.75, 0.25, 1.05, 0.3729, 1.5708]
  table2:
    boxes:
      - [0.305, 0.7515, 0.02, 0.0, 0.0, 0.7479, 0.0]
    cylinders:
      - [0.02, 0.75, -0.25, 0.7, 0.3729, 1.5708]
      - [0.02, 0.75, -0.25, -0.7, 0.3729, 1.5708]
      - [0.02, 0.75, 0.25, 0.7, 0.3729, 1.5708]
      - [0.02, 0.75, 0.25, -0.7, 0.3729, 1.5708]
  table3:
    boxes:
      - [0.305, 0.7515, 0.02, 0.0, -1.75, 0.7479, 0.0]
    cylinders:
      - [0.02, 0.75, -0.25, -1.05, 0.3729, 1.5708]
      - [0.02, 0.75, -0.25, -2.45, 0.3729, 1.5708]
      - [0.02, 0.75, 0.25, -1.05, 0.3729, 1.5708]
      - [0.02, 0.75, 0.25, -2.45, 0.3729, 1.5708]
objects:  # movable, on a surface: box [half x, y, z] or cylinder [r, h]; at [x, y, yaw]
  blue_box: {box: [0.035, 0.025, 0.1], at: [0.0, 0.0, 0.0], surface: table2}
goal:
  regions:
    blue_box: table3
seeds: [0]  # the scene is fixed: every seed gives the same one (a run's planner seed seeds the pose generators)
