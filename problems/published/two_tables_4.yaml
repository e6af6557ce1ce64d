# two_tables_4: converted from caelan/pybullet-planning, problems/json/two_tables_4.json (commit d536384; MIT (Copyright (c) 2019 Caelan Garrett))
# by `tampbench import pybullet-planning`. The robot is tampbench's (a holonomic base with two
# Panda arms, side grasps) standing where the file's PR2 stands.
# Approximations:
#   - `floorwalls`: its floor slab left out (the robot stands on z = 0)
domain: tabletop-v0
name: two_tables  # the family's name: a report plots its files against their number of objects
source:
  repository: caelan/pybullet-planning
  path: problems/json/two_tables_4.json
  commit: d536384dca2c890bbbdb5c14f07a3b7580201d8a
  licence: MIT (Copyright (c) 2019 Caelan Garrett)
  sha256: 720d7dc4f5a5445c899acbe1d4d57725d3554970a2e8563f036e1143ea2726ba
approximations:
  - "`floorwalls`: its floor slab left out (the robot stands on z = 0)"
robot_start: [-1.25, 0.0, 0.0]  # base x, y, yaw (m, m, rad)
surfaces:  # table tops: centre x, y, sides along x and y, top height (m)
  table1: {center: [2, 0.0], size: [0.61, 1.503], height: 0.7679}
  table2: {center: [-2, 0.0], size: [0.61, 1.503], height: 0.7679}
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
      - [0.305, 0.7515, 0.02, 2, 0.0, 0.7479, 0.0]
    cylinders:
      - [0.02, 0.75, 1.75, 0.7, 0.3729, 1.5708]
      - [0.02, 0.75, 1.75, -0.7, 0.3729, 1.5708]
      - [0.02, 0.75, 2.25, 0.7, 0.3729, 1.5708]
      - [0.02, 0.75, 2.25, -0.7, 0.3729, 1.5708]
  table2:
    boxes:
      - [0.305, 0.7515, 0.02, -2, 0.0, 0.7479, 0.0]
    cylinders:
      - [0.02, 0.75, -2.25, 0.7, 0.3729, 1.5708]
      - [0.02, 0.75, -2.25, -0.7, 0.3729, 1.5708]
      - [0.02, 0.75, -1.75, 0.7, 0.3729, 1.5708]
      - [0.02, 0.75, -1.75, -0.7, 0.3729, 1.5708]
objects:  # movable, on a surface: box [half x, y, z] or cylinder [r, h]; at [x, y, yaw]
  red1: {box: [0.035, 0.035, 0.1], at: [2.03904, 0.15751, 0.87243], surface: table1}
  red26: {box: [0.035, 0.035, 0.1], at: [2.25568, 0.34421, 1.82547], surface: table1}
  red29: {box: [0.035, 0.035, 0.1], at: [2.20436, -0.2812, 0.37621], surface: table1}
  red27: {box: [0.035, 0.035, 0.1], at: [2.24755, -0.53836, -2.55837], surface: table1}
  red2: {box: [0.035, 0.035, 0.1], at: [2.0787, 0.43969, -2.33671], surface: table1}
  red28: {box: [0.035, 0.035, 0.1], at: [1.7793, -0.66825, -0.30608], surface: table1}
  red35: {box: [0.035, 0.035, 0.1], at: [2.16753, 0.28772, -1.13638], surface: table1}
  red25: {box: [0.035, 0.035, 0.1], at: [1.75031, -0.00599, -1.79014], surface: table1}
  red31: {box: [0.035, 0.035, 0.1], at: [2.09156, -0.13118, 1.52072], surface: table1}
  red3: {box: [0.035, 0.035, 0.1], at: [1.79891, 0.21843, 3.01666], surface: table1}
  red23: {box: [0.035, 0.035, 0.1], at: [1.77449, -0.4514, -1.26287], surface: table1}
  red7: {box: [0.035, 0.035, 0.1], at: [2.25937, -0.07105, -1.70187], surface: table1}
  red40: {box: [0.035, 0.035, 0.1], at: [1.82423, 0.69646, 0.10426], surface: table1}
  red14: {box: [0.035, 0.035, 0.1], at: [1.76568, 0.34594, 3.03371], surface: table1}
  red6: {box: [0.035, 0.035, 0.1], at: [2.16935, -0.08197, 1.43129], surface: table1}
  red18: {box: [0.035, 0.035, 0.1], at: [2.23875, -0.70688, 1.37433], surface: table1}
  red39: {box: [0.035, 0.035, 0.1], at: [1.96998, 0.44866, 1.46719], surface: table1}
  red24: {box: [0.035, 0.035, 0.1], at: [2.12215, 0.69327, 1.08938], surface: table1}
  red11: {box: [0.035, 0.035, 0.1], at: [1.96045, -0.20358, -1.96167], surface: table1}
  red33: {box: [0.035, 0.035, 0.1], at: [1.79297, -0.21357, -2.20893], surface: table1}
  red22: {box: [0.035, 0.035, 0.1], at: [1.84743, -0.11805, 2.20679], surface: table1}
  red4: {box: [0.035, 0.035, 0.1], at: [1.949, -0.42446, -1.86763], surface: table1}
  red30: {box: [0.035, 0.035, 0.1], at: [1.93632, -0.04517, 1.73117], surface: table1}
  red8: {box: [0.035, 0.035, 0.1], at: [2.05124, -0.3541, -3.0778], surface: table1}
  red13: {box: [0.035, 0.035, 0.1], at: [1.98944, -0.62192, 1.44412], surface: table1}
  red12: {box: [0.035, 0.035, 0.1], at: [2.06557, 0.52801, -0.11288], surface: table1}
  red10: {box: [0.035, 0.035, 0.1], at: [1.97384, 0.31086, 1.17597], surface: table1}
  red15: {box: [0.035, 0.035, 0.1], at: [1.86575, 0.04856, -2.61898], surface: table1}
  red20: {box: [0.035, 0.035, 0.1], at: [1.79302, 0.44419, 0.84869], surface: table1}
  red9: {box: [0.035, 0.035, 0.1], at: [2.00086, -0.50483, 2.2944], surface: table1}
  red32: {box: [0.035, 0.035, 0.1], at: [1.89297, -0.28035, 0.96691], surface: table1}
  red37: {box: [0.035, 0.035, 0.1], at: [2.14147, -0.21275, -0.35659], surface: table1}
  red16: {box: [0.035, 0.035, 0.1], at: [1.87369, 0.38657, -1.51129], surface: table1}
  red5: {box: [0.035, 0.035, 0.1], at: [1.85882, 0.56914, 0.72305], surface: table1}
  blue1: {box: [0.035, 0.035, 0.1], at: [1.94351, 0.62466, -3.04116], surface: table1}
  red21: {box: [0.035, 0.035, 0.1], at: [1.78581, -0.53948, 1.03171], surface: table1}
  red36: {box: [0.035, 0.035, 0.1], at: [1.76281, 0.6149, -3.1375], surface: table1}
  red38: {box: [0.035, 0.035, 0.1], at: [1.91158, 0.13685, -0.6224], surface: table1}
  red19: {box: [0.035, 0.035, 0.1], at: [2.23275, 0.07361, -1.16492], surface: table1}
  red34: {box: [0.035, 0.035, 0.1], at: [2.16126, 0.49292, -0.46668], surface: table1}
  red17: {box: [0.035, 0.035, 0.1], at: [2.13102, -0.33638, -3.12834], surface: table1}
goal:
  regions:
    blue1: table2
seeds: [0]  # the scene is fixed: every seed gives the same one (a run's planner seed seeds the pose generators)
