# dinner: converted from caelan/pybullet-planning, problems/json/dinner.json (commit d536384; MIT (Copyright (c) 2019 Caelan Garrett))
# by `tampbench import pybullet-planning`. The robot is tampbench's (a holonomic base with two
# Panda arms, side grasps) standing where the file's PR2 stands.
# Approximations:
#   - `floorwalls`: its floor slab left out (the robot stands on z = 0)
#   - `table1`: a mesh that is not shipped, replaced by its bounding box
#   - `plate1`: a mesh that is not shipped, replaced by its bounding box
#   - `plate2`: a mesh that is not shipped, replaced by its bounding box
#   - `chair1`: a mesh that is not shipped, replaced by its bounding box
#   - `chair2`: a mesh that is not shipped, replaced by its bounding box
#   - `washer`: a mesh that is not shipped, replaced by its bounding box
#   - `microwave`: a mesh that is not shipped, replaced by its bounding box
#   - `green1` narrowed from 10.0 x 10.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `green2` narrowed from 10.0 x 10.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
domain: tabletop-v0
name: dinner  # the family's name: a report plots its files against their number of objects
source:
  repository: caelan/pybullet-planning
  path: problems/json/dinner.json
  commit: d536384dca2c890bbbdb5c14f07a3b7580201d8a
  licence: MIT (Copyright (c) 2019 Caelan Garrett)
  sha256: c38e8ec756d55159082bd077c2fa1970e98208e21df5ab24f9b2593dfa424423
approximations:
  - "`floorwalls`: its floor slab left out (the robot stands on z = 0)"
  - "`table1`: a mesh that is not shipped, replaced by its bounding box"
  - "`plate1`: a mesh that is not shipped, replaced by its bounding box"
  - "`plate2`: a mesh that is not shipped, replaced by its bounding box"
  - "`chair1`: a mesh that is not shipped, replaced by its bounding box"
  - "`chair2`: a mesh that is not shipped, replaced by its bounding box"
  - "`washer`: a mesh that is not shipped, replaced by its bounding box"
  - "`microwave`: a mesh that is not shipped, replaced by its bounding box"
  - "`green1` narrowed from 10.0 x 10.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`green2` narrowed from 10.0 x 10.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
robot_start: [0.0, 0.0, 0.0]  # base x, y, yaw (m, m, rad)
surfaces:  # table tops: centre x, y, sides along x and y, top height (m)
  table1: {center: [1.75, 0.0], size: [0.8, 1.2], height: 0.69997}
  shelves: {center: [-1.5, 1.75], size: [0.8, 0.28], height: 1.06}
  plate1: {center: [1.75002, -0.45], size: [0.22968, 0.22969], height: 0.72501}
  plate2: {center: [1.75002, 0.45], size: [0.22968, 0.22969], height: 0.72501}
  kitchen_table: {center: [0.5, 1.75], size: [1.2, 0.6], height: 0.7479}
  washer: {center: [-0.49999, 1.68815], size: [0.589, 0.67616], height: 0.87165, kind: sink}
  microwave: {center: [0.5, 1.77], size: [0.605, 0.38701], height: 1.075, kind: stove}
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
      - [0.4, 0.6, 0.35083, 1.75, 0.0, 0.34914, 0.0]
  plate1:
    boxes:
      - [0.11484, 0.11485, 0.01246, 1.75002, -0.45, 0.71255, 0.0]
  plate2:
    boxes:
      - [0.11484, 0.11485, 0.01246, 1.75002, 0.45, 0.71255, 0.0]
  chair1:
    boxes:
      - [0.25648, 0.26899, 0.37446, 1.74952, -0.72741, 0.37567, 0.0]
  chair2:
    boxes:
      - [0.25648, 0.26899, 0.37446, 1.75048, 0.72741, 0.37567, 0.0]
  shelves:
    boxes:
      - [0.4, 0.14, 0.01, -1.5, 1.75, 1.05, 0.0]
      - [0.4, 0.14, 0.01, -1.5, 1.75, 0.764, 0.0]
      - [0.4, 0.14, 0.01, -1.5, 1.75, 0.467, 0.0]
      - [0.4, 0.14, 0.01, -1.5, 1.75, 0.095, 0.0]
      - [0.01, 0.14, 0.53, -1.11, 1.75, 0.53, 0.0]
      - [0.01, 0.14, 0.53, -1.89, 1.75, 0.53, 0.0]
      - [0.4, 0.01, 0.53, -1.5, 1.88, 0.53, 0.0]
      - [0.4, 0.01, 0.0425, -1.5, 1.65, 0.0425, 0.0]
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
  blue1: {box: [0.035, 0.035, 0.1], at: [1.6, -0.1, 1.0472], surface: table1}
  blue2: {box: [0.035, 0.035, 0.1], at: [1.5, 0.15, 0.5236], surface: table1}
  cyan2: {box: [0.035, 0.035, 0.1], at: [1.7, 0.0, 0.7854], surface: table1}
  green1: {box: [0.035, 0.035, 0.05], at: [-1.7, 1.8, 0.0], surface: shelves}
  green2: {box: [0.035, 0.035, 0.05], at: [-1.3, 1.8, 0.0], surface: shelves}
  pink1: {box: [0.035, 0.035, 0.035], at: [-1.7, 1.7, 0.0], surface: shelves}
  pink2: {box: [0.035, 0.035, 0.035], at: [-1.3, 1.7, 0.0], surface: shelves}
  pink3: {box: [0.035, 0.035, 0.035], at: [-1.8, 1.8, 0.0], surface: shelves}
  pink4: {box: [0.035, 0.035, 0.035], at: [-1.2, 1.8, 0.0], surface: shelves}
goal:
  regions:
    green1: plate1
    green2: plate2
  poses:  # the object's centre x, y and its yaw at the end (m, m, rad)
    blue1: [1.5, -0.4, 0.0]
    blue2: [1.5, 0.4, 0.0]
    pink1: [-1.7, 1.7, 0.0]  # where it starts
    pink2: [-1.3, 1.7, 0.0]  # where it starts
    pink3: [-1.8, 1.8, 0.0]  # where it starts
    pink4: [-1.2, 1.8, 0.0]  # where it starts
  cleaned: [blue1, blue2, cyan2]  # put down on a sink
  cooked: [green1, green2]  # put down on a stove once cleaned
seeds: [0]  # the scene is fixed: every seed gives the same one (a run's planner seed seeds the pose generators)
