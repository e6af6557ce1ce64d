# kitchen: converted from caelan/pybullet-planning, problems/json/kitchen.json (commit d536384; MIT (Copyright (c) 2019 Caelan Garrett))
# by `tampbench import pybullet-planning`. The robot is tampbench's (a holonomic base with two
# Panda arms, side grasps) standing where the file's PR2 stands.
# Approximations:
#   - `floorwalls`: its floor slab left out (the robot stands on z = 0)
#   - `washer`: a mesh that is not shipped, replaced by its bounding box
#   - `microwave`: a mesh that is not shipped, replaced by its bounding box
domain: tabletop-v0
name: kitchen  # the family's name: a report plots its files against their number of objects
source:
  repository: caelan/pybullet-planning
  path: problems/json/kitchen.json
  commit: d536384dca2c890bbbdb5c14f07a3b7580201d8a
  licence: MIT (Copyright (c) 2019 Caelan Garrett)
  sha256: c6c5774d1a3ac677cecfad2cd2c55dede9a7f7872c2e088ffea42039d9176c8d
approximations:
  - "`floorwalls`: its floor slab left out (the robot stands on z = 0)"
  - "`washer`: a mesh that is not shipped, replaced by its bounding box"
  - "`microwave`: a mesh that is not shipped, replaced by its bounding box"
robot_start: [0.0, 0.0, 0.0]  # base x, y, yaw (m, m, rad)
surfaces:  # table tops: centre x, y, sides along x and y, top height (m)
  table1: {center: [1.75, 0.0], size: [0.61, 1.503], height: 0.7679}
  washer: {center: [-0.49999, 1.68815], size: [0.589, 0.67616], height: 0.87165, kind: sink}
  microwave: {center: [0.5, 1.77], size: [0.605, 0.38701], height: 1.075, kind: stove}
regions:  # on a surface: x_min, x_max, y_min, y_max (m)
  blue_goal: {surface: table1, box: [1.445, 2.055, -0.7515, -0.37575]}
  green_goal: {surface: table1, box: [1.445, 2.055, 0.37575, 0.7515]}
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
  washer:
    boxes:
      - [0.2945, 0.33808, 0.43583, -0.49999, 1.68815, 0.43583, 0.0]
  kitchen_table:
    boxes:
      - [0.6, 0.3, 0.015, 0.5, 1.75, 0.7329, 0.0]
    cylinders:
      - [0.027, 0.71, 1.02, 1.97, 0.3629, 1.5708]
      - [0.027, 0.71, 1.02, 1.53, 0.3629, 1.5708]
      - [0.027, 0.71, -0.02, 1.53, 0.3629, 1.5708]
      - [0.027, 0.71, -0.02, 1.97, 0.3629, 1.5708]
  microwave:
    boxes:
      - [0.3025, 0.1935, 0.1775, 0.5, 1.77, 0.8975, 0.0]
objects:  # movable, on a surface: box [half x, y, z] or cylinder [r, h]; at [x, y, yaw]
  blue: {box: [0.035, 0.035, 0.1], at: [1.65, 0.115, 1.0472], surface: table1}
  green: {box: [0.035, 0.035, 0.1], at: [1.55, -0.215, -2.61799], surface: table1}
  red1: {box: [0.035, 0.035, 0.1], at: [1.6, 0.615, 0.0], surface: table1}
  red2: {box: [0.035, 0.035, 0.1], at: [1.7, -0.415, 0.3927], surface: table1}
goal:
  regions:
    blue: blue_goal
    green: green_goal
  cleaned: [blue]  # put down on a sink
  cooked: [green]  # put down on a stove once cleaned
seeds: [0]  # the scene is fixed: every seed gives the same one (a run's planner seed seeds the pose generators)
