# move_several_32: converted from caelan/pybullet-planning, problems/json/move_several_32.json (commit d536384; MIT (Copyright (c) 2019 Caelan Garrett))
# by `tampbench import pybullet-planning`. The robot is tampbench's (a holonomic base with two
# Panda arms, side grasps) standing where the file's PR2 stands.
# Approximations:
#   - `floorwalls`: its floor slab left out (the robot stands on z = 0)
domain: tabletop-v0
name: move_several  # the family's name: a report plots its files against their number of objects
source:
  repository: caelan/pybullet-planning
  path: problems/json/move_several_32.json
  commit: d536384dca2c890bbbdb5c14f07a3b7580201d8a
  licence: MIT (Copyright (c) 2019 Caelan Garrett)
  sha256: cdc7914ca77c1532bc8b81a7b6f4d82e509e6ca0c9c58fad1255e9d5924f7757
approximations:
  - "`floorwalls`: its floor slab left out (the robot stands on z = 0)"
robot_start: [-1.5, 0.0, 0.0]  # base x, y, yaw (m, m, rad)
surfaces:  # table tops: centre x, y, sides along x and y, top height (m)
  table1: {center: [0.0, 0.0], size: [0.97658, 0.97658], height: 0.7}
  table2: {center: [1.5, 0.0], size: [0.97658, 0.97658], height: 0.7}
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
      - [0.48829, 0.48829, 0.35, 0.0, 0.0, 0.35, 0.0]
  table2:
    boxes:
      - [0.48829, 0.48829, 0.35, 1.5, 0.0, 0.35, 0.0]
objects:  # movable, on a surface: box [half x, y, z] or cylinder [r, h]; at [x, y, yaw]
  blue: {box: [0.035, 0.035, 0.1], at: [0.0, 0.0, 0.0], surface: table1}
  red8: {box: [0.035, 0.035, 0.1], at: [-0.17069, 0.20046, -2.85729], surface: table1}
  red28: {box: [0.035, 0.035, 0.1], at: [0.03494, 0.24137, 2.52389], surface: table1}
  red12: {box: [0.035, 0.035, 0.1], at: [0.33326, 0.09904, 0.12929], surface: table1}
  red16: {box: [0.035, 0.035, 0.1], at: [-0.21271, 0.11348, 1.15041], surface: table1}
  red23: {box: [0.035, 0.035, 0.1], at: [-0.1675, 0.35648, -2.69909], surface: table1}
  red20: {box: [0.035, 0.035, 0.1], at: [-0.35898, -0.32281, -1.75588], surface: table1}
  red13: {box: [0.035, 0.035, 0.1], at: [-0.11914, 0.00592, 2.11999], surface: table1}
  red25: {box: [0.035, 0.035, 0.1], at: [-0.12174, -0.35248, -0.11555], surface: table1}
  red1: {box: [0.035, 0.035, 0.1], at: [0.32986, -0.38972, -1.37065], surface: table1}
  red5: {box: [0.035, 0.035, 0.1], at: [0.22524, 0.21064, 0.91149], surface: table1}
  red27: {box: [0.035, 0.035, 0.1], at: [0.1963, -0.08264, 0.34876], surface: table1}
  red29: {box: [0.035, 0.035, 0.1], at: [-0.25787, -0.13642, -0.93727], surface: table1}
  red9: {box: [0.035, 0.035, 0.1], at: [0.2237, 0.31063, 2.98794], surface: table1}
  red14: {box: [0.035, 0.035, 0.1], at: [-0.35459, -0.06882, -1.25562], surface: table1}
  red21: {box: [0.035, 0.035, 0.1], at: [0.08817, 0.31672, 2.57382], surface: table1}
  red3: {box: [0.035, 0.035, 0.1], at: [-0.41552, 0.22151, -3.08172], surface: table1}
  red6: {box: [0.035, 0.035, 0.1], at: [-0.34097, 0.36965, 2.24824], surface: table1}
  red18: {box: [0.035, 0.035, 0.1], at: [0.2498, 0.01926, -0.83174], surface: table1}
  red22: {box: [0.035, 0.035, 0.1], at: [0.1553, 0.00399, -2.32053], surface: table1}
  red31: {box: [0.035, 0.035, 0.1], at: [0.40081, -0.30892, 1.54229], surface: table1}
  red10: {box: [0.035, 0.035, 0.1], at: [-0.06252, 0.29955, -1.15508], surface: table1}
  red32: {box: [0.035, 0.035, 0.1], at: [0.32989, 0.29999, -0.04087], surface: table1}
  red30: {box: [0.035, 0.035, 0.1], at: [0.38613, -0.08805, 0.30779], surface: table1}
  red17: {box: [0.035, 0.035, 0.1], at: [0.03164, -0.36457, 0.17318], surface: table1}
  red7: {box: [0.035, 0.035, 0.1], at: [-0.31609, 0.24833, -2.20554], surface: table1}
  red11: {box: [0.035, 0.035, 0.1], at: [0.20058, -0.31488, -0.72585], surface: table1}
  red26: {box: [0.035, 0.035, 0.1], at: [0.15346, 0.1102, -0.07272], surface: table1}
  red15: {box: [0.035, 0.035, 0.1], at: [0.33991, 0.1976, -0.83858], surface: table1}
  red19: {box: [0.035, 0.035, 0.1], at: [-0.28626, -0.41091, -0.39697], surface: table1}
  red24: {box: [0.035, 0.035, 0.1], at: [-0.41715, 0.41575, -0.3223], surface: table1}
  red2: {box: [0.035, 0.035, 0.1], at: [0.02281, -0.16714, -1.95265], surface: table1}
  red4: {box: [0.035, 0.035, 0.1], at: [-0.13247, -0.21763, -1.51094], surface: table1}
goal:
  regions:
    blue: table2
seeds: [0]  # the scene is fixed: every seed gives the same one (a run's planner seed seeds the pose generators)
