# exists_holding_blocked: converted from caelan/pybullet-planning, problems/json/exists_holding_blocked.json (commit d536384; MIT (Copyright (c) 2019 Caelan Garrett))
# by `tampbench import pybullet-planning`. The robot is tampbench's (a holonomic base with two
# Panda arms, side grasps) standing where the file's PR2 stands.
# Approximations:
#   - `floorwalls`: its floor slab left out (the robot stands on z = 0)
domain: tabletop-v0
name: exists_holding_blocked  # the family's name: a report plots its files against their number of objects
source:
  repository: caelan/pybullet-planning
  path: problems/json/exists_holding_blocked.json
  commit: d536384dca2c890bbbdb5c14f07a3b7580201d8a
  licence: MIT (Copyright (c) 2019 Caelan Garrett)
  sha256: 8f882787d65ee0ebc59b5b3404192ec99e09c6ad24203252e6f211339049ff67
approximations:
  - "`floorwalls`: its floor slab left out (the robot stands on z = 0)"
robot_start: [-2.5, 0.0, 0.0]  # base x, y, yaw (m, m, rad)
surfaces:  # table tops: centre x, y, sides along x and y, top height (m)
  table1: {center: [3.5, 0.0], size: [0.61, 1.503], height: 0.7679}
  table2: {center: [-3.5, 0.0], size: [0.61, 1.503], height: 0.7679}
regions: {}
obstacles:  # fixed: boxes [half x, y, z, centre x, y, z, yaw], cylinders [r, h, x, y, z, yaw]
  floorwalls:
    boxes:
      - [4, 0.01, 0.2, 0.0, -2, 0.2, 0.0]
      - [4, 0.01, 0.2, 0.0, 2, 0.2, 0.0]
      - [0.01, 2, 0.2, 4, 0.0, 0.2, 0.0]
      - [0.01, 2, 0.2, -4, 0.0, 0.2, 0.0]
  table1:
    boxes:
      - [0.305, 0.7515, 0.02, 3.5, 0.0, 0.7479, 0.0]
    cylinders:
      - [0.02, 0.75, 3.25, 0.7, 0.3729, 1.5708]
      - [0.02, 0.75, 3.25, -0.7, 0.3729, 1.5708]
      - [0.02, 0.75, 3.75, 0.7, 0.3729, 1.5708]
      - [0.02, 0.75, 3.75, -0.7, 0.3729, 1.5708]
  table2:
    boxes:
      - [0.305, 0.7515, 0.02, -3.5, 0.0, 0.7479, 0.0]
    cylinders:
      - [0.02, 0.75, -3.75, 0.7, 0.3729, 1.5708]
      - [0.02, 0.75, -3.75, -0.7, 0.3729, 1.5708]
      - [0.02, 0.75, -3.25, 0.7, 0.3729, 1.5708]
      - [0.02, 0.75, -3.25, -0.7, 0.3729, 1.5708]
  obst1:
    boxes:
      - [0.15, 0.025, 0.15, -3.5, 0.15, 0.9189, 0.0]
  obst2:
    boxes:
      - [0.15, 0.025, 0.15, -3.5, -0.15, 0.9189, 0.0]
  obst3:
    boxes:
      - [0.025, 0.15, 0.15, -3.65, 0.0, 0.9189, 0.0]
objects:  # movable, on a surface: box [half x, y, z] or cylinder [r, h]; at [x, y, yaw]
  green1: {box: [0.025, 0.025, 0.075], at: [3.5, 0.0, 0.0], surface: table1}
  green2: {box: [0.025, 0.025, 0.075], at: [-3.5, 0.0, 0.0], surface: table2}
  red2: {box: [0.025, 0.025, 0.075], at: [-3.4, 0.0, 0.0], surface: table2}
goal:
  regions: {}
  holding: {class: green, objects: [green1, green2]}  # any one of them
seeds: [0]  # the scene is fixed: every seed gives the same one (a run's planner seed seeds the pose generators)
