# separate_6: converted from caelan/pybullet-planning, problems/json/separate_6.json (commit d536384; MIT (Copyright (c) 2019 Caelan Garrett))
# by `tampbench import pybullet-planning`. The robot is tampbench's (a holonomic base with two
# Panda arms, side grasps) standing where the file's PR2 stands.
# Approximations:
#   - `floorwalls`: its floor slab left out (the robot stands on z = 0)
domain: tabletop-v0
name: separate  # the family's name: a report plots its files against their number of objects
source:
  repository: caelan/pybullet-planning
  path: problems/json/separate_6.json
  commit: d536384dca2c890bbbdb5c14f07a3b7580201d8a
  licence: MIT (Copyright (c) 2019 Caelan Garrett)
  sha256: 6b3eb2be07ada832725d4ac34e217d4edc9670b3effd8e95ca856f524f38ca57
approximations:
  - "`floorwalls`: its floor slab left out (the robot stands on z = 0)"
robot_start: [0.0, 0.0, 0.0]  # base x, y, yaw (m, m, rad)
surfaces:  # table tops: centre x, y, sides along x and y, top height (m)
  table1: {center: [1.75, 0.0], size: [0.61, 1.503], height: 0.7679}
  table2: {center: [0.0, -1.75], size: [1.503, 0.61], height: 0.7679}
  table3: {center: [-1.75, 0.0], size: [0.61, 1.503], height: 0.7679}
  table4: {center: [0.0, 1.75], size: [1.503, 0.61], height: 0.7679}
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
      - [0.305, 0.7515, 0.02, 1.75, 0.0, 0.7479, 0.0]
    cylinders:
      - [0.02, 0.75, 1.5, 0.7, 0.3729, 1.5708]
      - [0.02, 0.75, 1.5, -0.7, 0.3729, 1.5708]
      - [0.02, 0.75, 2, 0.7, 0.3729, 1.5708]
      - [0.02, 0.75, 2, -0.7, 0.3729, 1.5708]
  table2:
    boxes:
      - [0.7515, 0.305, 0.02, 0.0, -1.75, 0.7479, 0.0]
    cylinders:
      - [0.02, 0.75, 0.7, -1.5, 0.3729, 0.0]
      - [0.02, 0.75, -0.7, -1.5, 0.3729, 0.0]
      - [0.02, 0.75, 0.7, -2, 0.3729, 0.0]
      - [0.02, 0.75, -0.7, -2, 0.3729, 0.0]
  table3:
    boxes:
      - [0.305, 0.7515, 0.02, -1.75, 0.0, 0.7479, 0.0]
    cylinders:
      - [0.02, 0.75, -2, 0.7, 0.3729, 1.5708]
      - [0.02, 0.75, -2, -0.7, 0.3729, 1.5708]
      - [0.02, 0.75, -1.5, 0.7, 0.3729, 1.5708]
      - [0.02, 0.75, -1.5, -0.7, 0.3729, 1.5708]
  table4:
    boxes:
      - [0.7515, 0.305, 0.02, 0.0, 1.75, 0.7479, 0.0]
    cylinders:
      - [0.02, 0.75, 0.7, 2, 0.3729, 0.0]
      - [0.02, 0.75, -0.7, 2, 0.3729, 0.0]
      - [0.02, 0.75, 0.7, 1.5, 0.3729, 0.0]
      - [0.02, 0.75, -0.7, 1.5, 0.3729, 0.0]
objects:  # movable, on a surface: box [half x, y, z] or cylinder [r, h]; at [x, y, yaw]
  red5: {box: [0.035, 0.035, 0.1], at: [0.43487, -1.64623, 2.9423], surface: table2}
  blue4: {box: [0.035, 0.035, 0.1], at: [0.04513, -1.99756, 0.66445], surface: table2}
  red11: {box: [0.035, 0.035, 0.1], at: [0.12199, -1.80799, 1.30588], surface: table2}
  red6: {box: [0.035, 0.035, 0.1], at: [-0.52121, 1.99006, 2.0814], surface: table4}
  blue2: {box: [0.035, 0.035, 0.1], at: [-0.33736, 1.74547, -0.04487], surface: table4}
  red10: {box: [0.035, 0.035, 0.1], at: [-0.61381, -2.00354, 0.62681], surface: table2}
  red1: {box: [0.035, 0.035, 0.1], at: [0.59716, 1.66692, 2.84009], surface: table4}
  red2: {box: [0.035, 0.035, 0.1], at: [0.6607, -1.8963, 2.94484], surface: table2}
  red9: {box: [0.035, 0.035, 0.1], at: [-0.25055, -2.00151, -0.19038], surface: table2}
  red8: {box: [0.035, 0.035, 0.1], at: [0.33887, -2.00359, -0.6157], surface: table2}
  green6: {box: [0.035, 0.035, 0.1], at: [0.36742, -1.8472, 1.16513], surface: table2}
  green4: {box: [0.035, 0.035, 0.1], at: [-0.0871, -1.5646, -2.79685], surface: table2}
  green5: {box: [0.035, 0.035, 0.1], at: [-0.66304, 1.91816, -0.54923], surface: table4}
  red12: {box: [0.035, 0.035, 0.1], at: [0.08893, 1.89741, 0.88646], surface: table4}
  red7: {box: [0.035, 0.035, 0.1], at: [-0.1861, -1.92892, -2.25856], surface: table2}
  blue5: {box: [0.035, 0.035, 0.1], at: [0.52514, 1.82642, 1.76469], surface: table4}
  green3: {box: [0.035, 0.035, 0.1], at: [-0.07995, -1.82292, -2.6282], surface: table2}
  red3: {box: [0.035, 0.035, 0.1], at: [-0.22362, 1.57635, 2.74334], surface: table4}
  red4: {box: [0.035, 0.035, 0.1], at: [-0.14995, 2.00936, -1.51786], surface: table4}
  green2: {box: [0.035, 0.035, 0.1], at: [0.06644, -1.51775, -0.26704], surface: table2}
  blue1: {box: [0.035, 0.035, 0.1], at: [-0.65854, 1.59695, 2.25316], surface: table4}
  blue6: {box: [0.035, 0.035, 0.1], at: [-0.21241, 1.81522, -1.91805], surface: table4}
  blue3: {box: [0.035, 0.035, 0.1], at: [0.20563, 1.70922, 0.18093], surface: table4}
  green1: {box: [0.035, 0.035, 0.1], at: [-0.6621, -1.8497, 0.10532], surface: table2}
goal:
  regions:
    blue1: table3
    blue2: table3
    blue3: table3
    blue4: table3
    blue5: table3
    blue6: table3
    green1: table1
    green2: table1
    green3: table1
    green4: table1
    green5: table1
    green6: table1
seeds: [0]  # the scene is fixed: every seed gives the same one (a run's planner seed seeds the pose generators)
