# two_tables_3: converted from caelan/pybullet-planning, problems/json/two_tables_3.json (commit d536384; MIT (Copyright (c) 2019 Caelan Garrett))
# by `tampbench import pybullet-planning`. The robot is tampbench's (a holonomic base with two
# Panda arms, side grasps) standing where the file's PR2 stands.
# Approximations:
#   - `floorwalls`: its floor slab left out (the robot stands on z = 0)
domain: tabletop-v0
name: two_tables  # the family's name: a report plots its files against their number of objects
source:
  repository: caelan/pybullet-planning
  path: problems/json/two_tables_3.json
  commit: d536384dca2c890bbbdb5c14f07a3b7580201d8a
  licence: MIT (Copyright (c) 2019 Caelan Garrett)
  sha256: 4ada64a9d6c2c383be2aae9784dc6065a819631da49f7cbba2ef2518975cea06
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
  red25: {box: [0.035, 0.035, 0.1], at: [1.99157, -0.35628, 2.32087], surface: table1}
  red10: {box: [0.035, 0.035, 0.1], at: [2.18786, 0.18595, -0.64679], surface: table1}
  red24: {box: [0.035, 0.035, 0.1], at: [2.17592, -0.35084, 2.25627], surface: table1}
  red17: {box: [0.035, 0.035, 0.1], at: [1.89891, 0.21634, 1.77598], surface: table1}
  red26: {box: [0.035, 0.035, 0.1], at: [2.1257, -0.66619, -0.90877], surface: table1}
  red16: {box: [0.035, 0.035, 0.1], at: [2.01154, 0.637, 1.31728], surface: table1}
  blue1: {box: [0.035, 0.035, 0.1], at: [1.76455, -0.39806, -0.17682], surface: table1}
  red5: {box: [0.035, 0.035, 0.1], at: [1.88719, 0.37749, -2.98257], surface: table1}
  red29: {box: [0.035, 0.035, 0.1], at: [1.74857, -0.15463, -0.57332], surface: table1}
  red22: {box: [0.035, 0.035, 0.1], at: [2.04157, 0.45252, 2.9142], surface: table1}
  red23: {box: [0.035, 0.035, 0.1], at: [2.10912, 0.54223, -2.4712], surface: table1}
  red1: {box: [0.035, 0.035, 0.1], at: [2.25267, -0.20881, -0.79789], surface: table1}
  red30: {box: [0.035, 0.035, 0.1], at: [2.10522, 0.29682, -1.85143], surface: table1}
  red12: {box: [0.035, 0.035, 0.1], at: [1.89907, 0.51194, 0.20273], surface: table1}
  red20: {box: [0.035, 0.035, 0.1], at: [2.07876, -0.25825, 0.08141], surface: table1}
  red7: {box: [0.035, 0.035, 0.1], at: [1.81117, -0.05288, -0.61402], surface: table1}
  red8: {box: [0.035, 0.035, 0.1], at: [1.82581, -0.68474, 2.85546], surface: table1}
  red18: {box: [0.035, 0.035, 0.1], at: [2.21873, 0.01135, 1.08763], surface: table1}
  red27: {box: [0.035, 0.035, 0.1], at: [1.76519, 0.53806, 2.52919], surface: table1}
  red15: {box: [0.035, 0.035, 0.1], at: [1.85606, 0.0754, 0.31398], surface: table1}
  red19: {box: [0.035, 0.035, 0.1], at: [1.80599, -0.51284, 0.41808], surface: table1}
  red2: {box: [0.035, 0.035, 0.1], at: [1.94689, -0.61207, 2.85972], surface: table1}
  red6: {box: [0.035, 0.035, 0.1], at: [1.75131, -0.62228, 2.48481], surface: table1}
  red21: {box: [0.035, 0.035, 0.1], at: [2.18169, -0.46387, -2.7271], surface: table1}
  red4: {box: [0.035, 0.035, 0.1], at: [1.87814, -0.46224, -1.62781], surface: table1}
  red9: {box: [0.035, 0.035, 0.1], at: [2.1986, 0.42469, -3.05781], surface: table1}
  red14: {box: [0.035, 0.035, 0.1], at: [1.74358, -0.01736, 1.02321], surface: table1}
  red13: {box: [0.035, 0.035, 0.1], at: [1.91781, -0.20486, 1.23946], surface: table1}
  red3: {box: [0.035, 0.035, 0.1], at: [2.00676, 0.07061, 3.05283], surface: table1}
  red28: {box: [0.035, 0.035, 0.1], at: [1.75754, -0.24867, 1.81267], surface: table1}
  red11: {box: [0.035, 0.035, 0.1], at: [2.06453, 0.1428, 2.50122], surface: table1}
goal:
  regions:
    blue1: table2
seeds: [0]  # the scene is fixed: every seed gives the same one (a run's planner seed seeds the pose generators)
