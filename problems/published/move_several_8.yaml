# move_several_8: converted from caelan/pybullet-planning, problems/json/move_several_8.json (commit d536384; MIT (Copyright (c) 2019 Caelan Garrett))
# by `tampbench import pybullet-planning`. The robot is tampbench's (a holonomic base with two
# Panda arms, side grasps) standing where the file's PR2 stands.
# Approximations:
#   - `floorwalls`: its floor slab left out (the robot stands on z = 0)
domain: tabletop-v0
name: move_several  # the family's name: a report plots its files against their number of objects
source:
  repository: caelan/pybullet-planning
  path: problems/json/move_several_8.json
  commit: d536384dca2c890bbbdb5c14f07a3b7580201d8a
  licence: MIT (Copyright (c) 2019 Caelan Garrett)
  sha256: 980a1524773d4e555f0d60c903588717f9ef98e374a4fbea4f19bfe4b578d11f
approximations:
  - "`floorwalls`: its floor slab left out (the robot stands on z = 0)"
robot_start: [-1.5, 0.0, 0.0]  # base x, y, yaw (m, m, rad)
surfaces:  # table tops: centre x, y, sides along x and y, top height (m)
  table1: {center: [0.0, 0.0], size: [0.51, 0.51], height: 0.7}
  table2: {center: [1.5, 0.0], size: [0.51, 0.51], height: 0.7}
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
      - [0.255, 0.255, 0.35, 0.0, 0.0, 0.35, 0.0]
  table2:
    boxes:
      - [0.255, 0.255, 0.35, 1.5, 0.0, 0.35, 0.0]
objects:  # movable, on a surface: box [half x, y, z] or cylinder [r, h]; at [x, y, yaw]
  blue: {box: [0.035, 0.035, 0.1], at: [0.0, 0.0, 0.0], surface: table1}
  red6: {box: [0.035, 0.035, 0.1], at: [-0.12013, 0.02888, -0.38462], surface: table1}
  red1: {box: [0.035, 0.035, 0.1], at: [0.0333, -0.07083, -0.01609], surface: table1}
  red7: {box: [0.035, 0.035, 0.1], at: [0.12185, 0.17373, -0.01533], surface: table1}
  red8: {box: [0.035, 0.035, 0.1], at: [0.03748, 0.08201, -0.38823], surface: table1}
  red2: {box: [0.035, 0.035, 0.1], at: [-0.15069, -0.18399, 0.30622], surface: table1}
  red3: {box: [0.035, 0.035, 0.1], at: [-0.02861, -0.14238, -2.37934], surface: table1}
  red5: {box: [0.035, 0.035, 0.1], at: [-0.11368, -0.06941, -1.82756], surface: table1}
  red4: {box: [0.035, 0.035, 0.1], at: [0.12232, -0.10264, -2.4513], surface: table1}
goal:
  regions:
    blue: table2
seeds: [0]  # the scene is fixed: every seed gives the same one (a run's planner seed seeds the pose generators)
