# blocked: converted from caelan/pybullet-planning, problems/json/blocked.json (commit d536384; MIT (Copyright (c) 2019 Caelan Garrett))
# by `tampbench import pybullet-planning`. The robot is tampbench's (a holonomic base with two
# Panda arms, side grasps) standing where the file's PR2 stands.
# Approximations:
#   - `floorwalls`: its floor slab left out (the robot stands on z = 0)
domain: tabletop-v0
name: blocked  # the family's name: a report plots its files against their number of objects
source:
  repository: caelan/pybullet-planning
  path: problems/json/blocked.json
  commit: d536384dca2c890bbbdb5c14f07a3b7580201d8a
  licence: MIT (Copyright (c) 2019 Caelan Garrett)
  sha256: d8268ef96daabab3d0349a05bb4a327e9b0a938af5dd0f9bb45d158ff6a7a375
approximations:
  - "`floorwalls`: its floor slab left out (the robot stands on z = 0)"
robot_start: [0.0, 0.0, 0.0]  # base x, y, yaw (m, m, rad)
surfaces:  # table tops: centre x, y, sides along x and y, top height (m)
  table1: {center: [1.75, 0.0], size: [0.61, 1.503], height: 0.7679}
  table2: {center: [0.0, -1.75], size: [1.503, 0.61], height: 0.7679}
regions:  # on a surface: x_min, x_max, y_min, y_max (m)
  green_goal: {surface: table1, box: [1.445, 2.055, -0.7515, 0.0]}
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
  ikeashelf1:
    boxes:
      - [0.14, 0.4, 0.01, -2, -1.5, 1.05, 0.0]
      - [0.14, 0.4, 0.01, -2, -1.5, 0.764, 0.0]
      - [0.14, 0.4, 0.01, -2, -1.5, 0.467, 0.0]
      - [0.14, 0.4, 0.01, -2, -1.5, 0.095, 0.0]
      - [0.14, 0.01, 0.53, -2, -1.11, 0.53, 0.0]
      - [0.14, 0.01, 0.53, -2, -1.89, 0.53, 0.0]
      - [0.01, 0.4, 0.53, -2.13, -1.5, 0.53, 0.0]
      - [0.01, 0.4, 0.0425, -1.9, -1.5, 0.0425, 0.0]
  ikeatable1:
    boxes:
      - [0.3, 0.6, 0.015, -1.5, 1.5, 0.7329, -0.7854]
    cylinders:
      - [0.027, 0.71, -1.71213, 0.97674, 0.3629, -0.7854]
      - [0.027, 0.71, -2.02326, 1.28787, 0.3629, -0.7854]
      - [0.027, 0.71, -1.28787, 2.02326, 0.3629, -0.7854]
      - [0.027, 0.71, -0.97674, 1.71213, 0.3629, -0.7854]
  cabinet1:
    boxes:
      - [0.121, 0.331, 0.009, -1.5, 1.5, 1.4329, -0.7854]
      - [0.121, 0.331, 0.009, -1.5, 1.5, 1.2949, -0.7854]
      - [0.121, 0.331, 0.009, -1.5, 1.5, 0.9919, -0.7854]
      - [0.121, 0.331, 0.021, -1.5, 1.5, 0.7689, -0.7854]
      - [0.121, 0.009, 0.347, -1.27231, 1.72769, 1.0949, -0.7854]
      - [0.121, 0.009, 0.347, -1.72769, 1.27231, 1.0949, -0.7854]
      - [0.001, 0.331, 0.347, -1.58485, 1.58485, 1.0949, -0.7854]
objects:  # movable, on a surface: box [half x, y, z] or cylinder [r, h]; at [x, y, yaw]
  green_box: {box: [0.035, 0.025, 0.1], at: [1.75, 0.25, 0.0], surface: table1}
  red_box1: {box: [0.035, 0.025, 0.1], at: [1.6, 0.25, 0.0], surface: table1}
  red_box2: {box: [0.035, 0.025, 0.1], at: [1.9, 0.25, 0.0], surface: table1}
  red_box3: {box: [0.035, 0.025, 0.1], at: [1.75, 0.1, 0.0], surface: table1}
  red_box4: {box: [0.035, 0.025, 0.1], at: [1.75, 0.4, 0.0], surface: table1}
goal:
  regions:
    green_box: green_goal
seeds: [0]  # the scene is fixed: every seed gives the same one (a run's planner seed seeds the pose generators)
