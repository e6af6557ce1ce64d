# move_several_12: converted from caelan/pybullet-planning, problems/json/move_several_12.json (commit d536384; MIT (Copyright (c) 2019 Caelan Garrett))
# by `tampbench import pybullet-planning`. The robot is tampbench's (a holonomic base with two
# Panda arms, side grasps) standing where the file's PR2 stands.
# Approximations:
#   - `floorwalls`: its floor slab left out (the robot stands on z = 0)
domain: tabletop-v0
name: move_several  # the family's name: a report plots its files against their number of objects
source:
  repository: caelan/pybullet-planning
  path: problems/json/move_several_12.json
  commit: d536384dca2c890bbbdb5c14f07a3b7580201d8a
  licence: MIT (Copyright (c) 2019 Caelan Garrett)
  sha256: a121a8ccfcd725a3a972aac7a693a55bbad33ad19671a6583596a1c983709880
approximations:
  - "`floorwalls`: its floor slab left out (the robot stands on z = 0)"
robot_start: [-1.5, 0.0, 0.0]  # base x, y, yaw (m, m, rad)
surfaces:  # table tops: centre x, y, sides along x and y, top height (m)
  table1: {center: [0.0, 0.0], size: [0.61294, 0.61294], height: 0.7}
  table2: {center: [1.5, 0.0], size: [0.61294, 0.61294], height: 0.7}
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
      - [0.30647, 0.30647, 0.35, 0.0, 0.0, 0.35, 0.0]
  table2:
    boxes:
      - [0.30647, 0.30647, 0.35, 1.5, 0.0, 0.35, 0.0]
objects:  # movable, on a surface: box [half x, y, z] or cylinder [r, h]; at [x, y, yaw]
  blue: {box: [0.035, 0.035, 0.1], at: [0.0, 0.0, 0.0], surface: table1}
  red3: {box: [0.035, 0.035, 0.1], at: [0.16144, 0.22633, 1.12698], surface: table1}
  red12: {box: [0.035, 0.035, 0.1], at: [0.14139, -0.18481, 0.92296], surface: table1}
  red6: {box: [0.035, 0.035, 0.1], at: [-0.21564, 0.20905, 0.75821], surface: table1}
  red7: {box: [0.035, 0.035, 0.1], at: [0.18779, 0.03086, -1.45814], surface: table1}
  red4: {box: [0.035, 0.035, 0.1], at: [-0.21083, -0.12415, 1.79049], surface: table1}
  red1: {box: [0.035, 0.035, 0.1], at: [0.2181, -0.14382, -0.42039], surface: table1}
  red9: {box: [0.035, 0.035, 0.1], at: [0.13824, -0.09169, 0.86044], surface: table1}
  red8: {box: [0.035, 0.035, 0.1], at: [-0.1046, 0.11935, 1.33915], surface: table1}
  red5: {box: [0.035, 0.035, 0.1], at: [-0.05949, 0.20167, -1.34068], surface: table1}
  red11: {box: [0.035, 0.035, 0.1], at: [-0.22192, 0.03533, -0.18035], surface: table1}
  red10: {box: [0.035, 0.035, 0.1], at: [0.00271, 0.08175, -1.8411], surface: table1}
  red2: {box: [0.035, 0.035, 0.1], at: [0.24261, -0.23914, -2.42675], surface: table1}
goal:
  regions:
    blue: table2
seeds: [0]  # the scene is fixed: every seed gives the same one (a run's planner seed seeds the pose generators)
