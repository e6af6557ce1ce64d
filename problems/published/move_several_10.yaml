# move_several_10: converted from caelan/pybullet-planning, problems/json/move_several_10.json (commit d536384; MIT (Copyright (c) 2019 Caelan Garrett))
# by `tampbench import pybullet-planning`. The robot is tampbench's (a holonomic base with two
# Panda arms, side grasps) standing where the file's PR2 stands.
# Approximations:
#   - `floorwalls`: its floor slab left out (the robot stands on z = 0)
domain: tabletop-v0
name: move_several  # the family's name: a report plots its files against their number of objects
source:
  repository: caelan/pybullet-planning
  path: problems/json/move_several_10.json
  commit: d536384dca2c890bbbdb5c14f07a3b7580201d8a
  licence: MIT (Copyright (c) 2019 Caelan Garrett)
  sha256: 7195725efd736dd2681cc355684549a184bd6487c3a1c099f02cb502b24b8c7d
approximations:
  - "`floorwalls`: its floor slab left out (the robot stands on z = 0)"
robot_start: [-1.5, 0.0, 0.0]  # base x, y, yaw (m, m, rad)
surfaces:  # table tops: centre x, y, sides along x and y, top height (m)
  table1: {center: [0.0, 0.0], size: [0.56383, 0.56383], height: 0.7}
  table2: {center: [1.5, 0.0], size: [0.56383, 0.56383], height: 0.7}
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
      - [0.28191, 0.28191, 0.35, 0.0, 0.0, 0.35, 0.0]
  table2:
    boxes:
      - [0.28191, 0.28191, 0.35, 1.5, 0.0, 0.35, 0.0]
objects:  # movable, on a surface: box [half x, y, z] or cylinder [r, h]; at [x, y, yaw]
  blue: {box: [0.035, 0.035, 0.1], at: [0.0, 0.0, 0.0], surface: table1}
  red4: {box: [0.035, 0.035, 0.1], at: [-0.19654, 0.07411, -1.31114], surface: table1}
  red7: {box: [0.035, 0.035, 0.1], at: [0.13025, -0.00075, -2.63851], surface: table1}
  red10: {box: [0.035, 0.035, 0.1], at: [0.19703, -0.17411, -2.96064], surface: table1}
  red3: {box: [0.035, 0.035, 0.1], at: [0.16486, 0.23551, 0.3036], surface: table1}
  red1: {box: [0.035, 0.035, 0.1], at: [-0.19646, -0.16764, 1.63305], surface: table1}
  red2: {box: [0.035, 0.035, 0.1], at: [-0.15569, 0.22522, -2.37826], surface: table1}
  red8: {box: [0.035, 0.035, 0.1], at: [0.18056, 0.14785, 2.26469], surface: table1}
  red6: {box: [0.035, 0.035, 0.1], at: [0.18868, -0.08375, 0.62571], surface: table1}
  red5: {box: [0.035, 0.035, 0.1], at: [0.04788, -0.17751, 0.86934], surface: table1}
  red9: {box: [0.035, 0.035, 0.1], at: [-0.13731, -0.06776, 0.70893], surface: table1}
goal:
  regions:
    blue: table2
seeds: [0]  # the scene is fixed: every seed gives the same one (a run's planner seed seeds the pose generators)
