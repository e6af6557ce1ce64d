# separate_4: converted from caelan/pybullet-planning, problems/json/separate_4.json (commit d536384; MIT (Copyright (c) 2019 Caelan Garrett))
# by `tampbench import pybullet-planning`. The robot is tampbench's (a holonomic base with two
# Panda arms, side grasps) standing where the file's PR2 stands.
# Approximations:
#   - `floorwalls`: its floor slab left out (the robot stands on z = 0)
domain: tabletop-v0
name: separate  # the family's name: a report plots its files against their number of objects
source:
  repository: caelan/pybullet-planning
  path: problems/json/separate_4.json
  commit: d536384dca2c890bbbdb5c14f07a3b7580201d8a
  licence: MIT (Copyright (c) 2019 Caelan Garrett)
  sha256: c322ea91059dbd3f2a7039655820752d1b74cdf0bfce85d6cccec1e1a98ef1d2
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
  red3: {box: [0.035, 0.035, 0.1], at: [0.03216, 1.75121, -0.57698], surface: table4}
  red5: {box: [0.035, 0.035, 0.1], at: [-0.28468, 1.84901, 0.49226], surface: table4}
  red6: {box: [0.035, 0.035, 0.1], at: [-0.06656, -1.98304, -1.55662], surface: table2}
  green4: {box: [0.035, 0.035, 0.1], at: [0.30047, 1.90454, 2.94012], surface: table4}
  red4: {box: [0.035, 0.035, 0.1], at: [0.63717, 1.57304, -1.04987], surface: table4}
  green2: {box: [0.035, 0.035, 0.1], at: [-0.68352, 2.00658, 0.31819], surface: table4}
  blue1: {box: [0.035, 0.035, 0.1], at: [-0.25788, -1.75859, -0.13911], surface: table2}
  blue3: {box: [0.035, 0.035, 0.1], at: [0.69985, -1.82447, 1.93968], surface: table2}
  green3: {box: [0.035, 0.035, 0.1], at: [0.00247, -1.5302, -1.22716], surface: table2}
  blue4: {box: [0.035, 0.035, 0.1], at: [0.58579, 1.49414, -2.17871], surface: table4}
  green1: {box: [0.035, 0.035, 0.1], at: [0.54617, -1.97629, 1.47829], surface: table2}
  red2: {box: [0.035, 0.035, 0.1], at: [-0.68511, -1.92431, 1.04275], surface: table2}
  blue2: {box: [0.035, 0.035, 0.1], at: [-0.44573, -1.6022, -1.34939], surface: table2}
  red7: {box: [0.035, 0.035, 0.1], at: [-0.61027, -1.73413, 2.57183], surface: table2}
  red1: {box: [0.035, 0.035, 0.1], at: [-0.32709, -1.56456, 2.88268], surface: table2}
  red8: {box: [0.035, 0.035, 0.1], at: [-0.04332, 1.93049, -2.71473], surface: table4}
goal:
  regions:
    blue1: table3
    blue2: table3
    blue3: table3
    blue4: table3
    green1: table1
    green2: table1
    green3: table1
    green4: table1
seeds: [0]  # the scene is fixed: every seed gives the same one (a run's planner seed seeds the pose generators)
