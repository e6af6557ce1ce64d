# move_several_18: converted from caelan/pybullet-planning, problems/json/move_several_18.json (commit d536384; MIT (Copyright (c) 2019 Caelan Garrett))
# by `tampbench import pybullet-planning`. The robot is tampbench's (a holonomic base with two
# Panda arms, side grasps) standing where the file's PR2 stands.
# Approximations:
#   - `floorwalls`: its floor slab left out (the robot stands on z = 0)
domain: tabletop-v0
name: move_several  # the family's name: a report plots its files against their number of objects
source:
  repository: caelan/pybullet-planning
  path: problems/json/move_several_18.json
  commit: d536384dca2c890bbbdb5c14f07a3b7580201d8a
  licence: MIT (Copyright (c) 2019 Caelan Garrett)
  sha256: d097db3b887c6978ac07a86ed38f18101f0c90672d1b7a67ca1e992bf07ae0c0
approximations:
  - "`floorwalls`: its floor slab left out (the robot stands on z = 0)"
robot_start: [-1.5, 0.0, 0.0]  # base x, y, yaw (m, m, rad)
surfaces:  # table tops: centre x, y, sides along x and y, top height (m)
  table1: {center: [0.0, 0.0], size: [0.74101, 0.74101], height: 0.7}
  table2: {center: [1.5, 0.0], size: [0.74101, 0.74101], height: 0.7}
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
      - [0.37051, 0.37051, 0.35, 0.0, 0.0, 0.35, 0.0]
  table2:
    boxes:
      - [0.37051, 0.37051, 0.35, 1.5, 0.0, 0.35, 0.0]
objects:  # movable, on a surface: box [half x, y, z] or cylinder [r, h]; at [x, y, yaw]
  blue: {box: [0.035, 0.035, 0.1], at: [0.0, 0.0, 0.0], surface: table1}
  red10: {box: [0.035, 0.035, 0.1], at: [0.2552, -0.14774, 1.54484], surface: table1}
  red16: {box: [0.035, 0.035, 0.1], at: [-0.14241, 0.03833, 0.22323], surface: table1}
  red9: {box: [0.035, 0.035, 0.1], at: [0.28725, -0.02039, -1.94629], surface: table1}
  red8: {box: [0.035, 0.035, 0.1], at: [-0.14287, -0.19318, -0.5206], surface: table1}
  red3: {box: [0.035, 0.035, 0.1], at: [-0.29187, 0.19495, -2.45139], surface: table1}
  red6: {box: [0.035, 0.035, 0.1], at: [-0.0648, -0.14271, 0.21067], surface: table1}
  red7: {box: [0.035, 0.035, 0.1], at: [-0.20987, -0.32085, -1.2637], surface: table1}
  red12: {box: [0.035, 0.035, 0.1], at: [0.26597, 0.23065, -2.22883], surface: table1}
  red2: {box: [0.035, 0.035, 0.1], at: [-0.11984, 0.11845, -1.53781], surface: table1}
  red1: {box: [0.035, 0.035, 0.1], at: [0.17827, 0.02362, -0.97511], surface: table1}
  red13: {box: [0.035, 0.035, 0.1], at: [0.07068, -0.28525, -0.79579], surface: table1}
  red14: {box: [0.035, 0.035, 0.1], at: [-0.17911, -0.10759, -2.12106], surface: table1}
  red15: {box: [0.035, 0.035, 0.1], at: [0.17403, -0.32572, 0.17844], surface: table1}
  red18: {box: [0.035, 0.035, 0.1], at: [-0.3312, -0.00383, -3.01566], surface: table1}
  red5: {box: [0.035, 0.035, 0.1], at: [-0.12614, 0.29575, 2.06866], surface: table1}
  red17: {box: [0.035, 0.035, 0.1], at: [-0.30184, 0.32192, 0.06889], surface: table1}
  red4: {box: [0.035, 0.035, 0.1], at: [-0.27541, -0.10535, -1.40035], surface: table1}
  red11: {box: [0.035, 0.035, 0.1], at: [0.13061, 0.28923, -0.96658], surface: table1}
goal:
  regions:
    blue: table2
seeds: [0]  # the scene is fixed: every seed gives the same one (a run's planner seed seeds the pose generators)
