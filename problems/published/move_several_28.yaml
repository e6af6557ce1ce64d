# move_several_28: converted from caelan/pybullet-planning, problems/json/move_several_28.json (commit d536384; MIT (Copyright (c) 2019 Caelan Garrett))
# by `tampbench import pybullet-planning`. The robot is tampbench's (a holonomic base with two
# Panda arms, side grasps) standing where the file's PR2 stands.
# Approximations:
#   - `floorwalls`: its floor slab left out (the robot stands on z = 0)
domain: tabletop-v0
name: move_several  # the family's name: a report plots its files against their number of objects
source:
  repository: caelan/pybullet-planning
  path: problems/json/move_several_28.json
  commit: d536384dca2c890bbbdb5c14f07a3b7580201d8a
  licence: MIT (Copyright (c) 2019 Caelan Garrett)
  sha256: 1e719cdd960877ca4415863737c1a7c19e65bc27b22a3640d11649aac08062ac
approximations:
  - "`floorwalls`: its floor slab left out (the robot stands on z = 0)"
robot_start: [-1.5, 0.0, 0.0]  # base x, y, yaw (m, m, rad)
surfaces:  # table tops: centre x, y, sides along x and y, top height (m)
  table1: {center: [0.0, 0.0], size: [0.91548, 0.91548], height: 0.7}
  table2: {center: [1.5, 0.0], size: [0.91548, 0.91548], height: 0.7}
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
      - [0.45774, 0.45774, 0.35, 0.0, 0.0, 0.35, 0.0]
  table2:
    boxes:
      - [0.45774, 0.45774, 0.35, 1.5, 0.0, 0.35, 0.0]
objects:  # movable, on a surface: box [half x, y, z] or cylinder [r, h]; at [x, y, yaw]
  blue: {box: [0.035, 0.035, 0.1], at: [0.0, 0.0, 0.0], surface: table1}
  red14: {box: [0.035, 0.035, 0.1], at: [-0.27458, 0.23024, -2.9692], surface: table1}
  red4: {box: [0.035, 0.035, 0.1], at: [-0.06908, -0.095, 0.3889], surface: table1}
  red17: {box: [0.035, 0.035, 0.1], at: [-0.18716, -0.11211, -1.12583], surface: table1}
  red27: {box: [0.035, 0.035, 0.1], at: [0.21058, -0.00191, -1.74733], surface: table1}
  red28: {box: [0.035, 0.035, 0.1], at: [-0.28096, -0.20593, -0.57473], surface: table1}
  red5: {box: [0.035, 0.035, 0.1], at: [-0.11535, -0.31037, 2.29075], surface: table1}
  red7: {box: [0.035, 0.035, 0.1], at: [-0.21555, -0.26071, -3.02357], surface: table1}
  red10: {box: [0.035, 0.035, 0.1], at: [-0.33988, 0.34976, -0.4807], surface: table1}
  red22: {box: [0.035, 0.035, 0.1], at: [-0.12226, 0.31557, -0.49361], surface: table1}
  red2: {box: [0.035, 0.035, 0.1], at: [0.35095, 0.18482, 0.88977], surface: table1}
  red12: {box: [0.035, 0.035, 0.1], at: [-0.08088, 0.00348, 1.26668], surface: table1}
  red6: {box: [0.035, 0.035, 0.1], at: [0.23723, 0.22248, 0.0995], surface: table1}
  red15: {box: [0.035, 0.035, 0.1], at: [-0.19607, 0.34745, -0.73817], surface: table1}
  red24: {box: [0.035, 0.035, 0.1], at: [0.35451, -0.3413, 0.31066], surface: table1}
  red3: {box: [0.035, 0.035, 0.1], at: [-0.14473, 0.22844, -2.71606], surface: table1}
  red13: {box: [0.035, 0.035, 0.1], at: [0.0319, -0.30864, 1.83103], surface: table1}
  red16: {box: [0.035, 0.035, 0.1], at: [0.14497, -0.27378, -0.95388], surface: table1}
  red8: {box: [0.035, 0.035, 0.1], at: [0.39979, -0.04771, -2.45843], surface: table1}
  red23: {box: [0.035, 0.035, 0.1], at: [0.3785, 0.08332, -2.17229], surface: table1}
  red21: {box: [0.035, 0.035, 0.1], at: [0.15859, -0.10254, 2.75684], surface: table1}
  red19: {box: [0.035, 0.035, 0.1], at: [-0.10855, -0.19328, -0.53074], surface: table1}
  red25: {box: [0.035, 0.035, 0.1], at: [0.18575, 0.38731, 0.59623], surface: table1}
  red11: {box: [0.035, 0.035, 0.1], at: [0.24555, -0.16339, 2.38815], surface: table1}
  red9: {box: [0.035, 0.035, 0.1], at: [-0.38404, 0.03087, 2.78497], surface: table1}
  red18: {box: [0.035, 0.035, 0.1], at: [0.07965, 0.34312, 0.28532], surface: table1}
  red1: {box: [0.035, 0.035, 0.1], at: [0.07494, -0.37292, 1.95717], surface: table1}
  red26: {box: [0.035, 0.035, 0.1], at: [-0.06673, 0.10442, 0.45208], surface: table1}
  red20: {box: [0.035, 0.035, 0.1], at: [-0.3868, -0.35357, -0.31623], surface: table1}
goal:
  regions:
    blue: table2
seeds: [0]  # the scene is fixed: every seed gives the same one (a run's planner seed seeds the pose generators)
