# separate_7: converted from caelan/pybullet-planning, problems/json/separate_7.json (commit d536384; MIT (Copyright (c) 2019 Caelan Garrett))
# by `tampbench import pybullet-planning`. The robot is tampbench's (a holonomic base with two
# Panda arms, side grasps) standing where the file's PR2 stands.
# Approximations:
#   - `floorwalls`: its floor slab left out (the robot stands on z = 0)
domain: tabletop-v0
name: separate  # the family's name: a report plots its files against their number of objects
source:
  repository: caelan/pybullet-planning
  path: problems/json/separate_7.json
  commit: d536384dca2c890bbbdb5c14f07a3b7580201d8a
  licence: MIT (Copyright (c) 2019 Caelan Garrett)
  sha256: 031466806ccc9a759a6e8f2e576b80adb387b2681ec38cb2e91f8e89855ae6dc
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
  red3: {box: [0.035, 0.035, 0.1], at: [-0.0239, -1.57564, 2.11386], surface: table2}
  red2: {box: [0.035, 0.035, 0.1], at: [-0.36316, -1.64277, -1.98276], surface: table2}
  green5: {box: [0.035, 0.035, 0.1], at: [-0.091, -1.79998, 1.71033], surface: table2}
  red14: {box: [0.035, 0.035, 0.1], at: [-0.13023, -1.4998, -3.08912], surface: table2}
  blue1: {box: [0.035, 0.035, 0.1], at: [-0.42161, 1.61068, 1.2825], surface: table4}
  green1: {box: [0.035, 0.035, 0.1], at: [-0.65843, -1.63454, -1.01151], surface: table2}
  red7: {box: [0.035, 0.035, 0.1], at: [-0.2607, 1.98967, -2.67142], surface: table4}
  red9: {box: [0.035, 0.035, 0.1], at: [0.00879, -1.83727, 0.00451], surface: table2}
  blue4: {box: [0.035, 0.035, 0.1], at: [-0.2014, -1.90894, 1.6895], surface: table2}
  blue3: {box: [0.035, 0.035, 0.1], at: [-0.69722, 1.67995, -2.41921], surface: table4}
  green6: {box: [0.035, 0.035, 0.1], at: [-0.25067, -2.01063, 0.08582], surface: table2}
  green3: {box: [0.035, 0.035, 0.1], at: [0.11309, -1.82901, 2.22807], surface: table2}
  red1: {box: [0.035, 0.035, 0.1], at: [0.08494, -1.60721, 1.20296], surface: table2}
  blue6: {box: [0.035, 0.035, 0.1], at: [0.01165, 1.62614, 2.36511], surface: table4}
  red13: {box: [0.035, 0.035, 0.1], at: [-0.53787, -1.99558, -1.41644], surface: table2}
  blue5: {box: [0.035, 0.035, 0.1], at: [-0.40802, 1.74266, -0.98527], surface: table4}
  blue2: {box: [0.035, 0.035, 0.1], at: [0.44636, -1.87587, -3.03428], surface: table2}
  red12: {box: [0.035, 0.035, 0.1], at: [-0.40768, -1.53479, 3.05451], surface: table2}
  green2: {box: [0.035, 0.035, 0.1], at: [0.20223, 1.88734, -2.18403], surface: table4}
  red4: {box: [0.035, 0.035, 0.1], at: [0.15369, 1.99372, 2.09754], surface: table4}
  blue7: {box: [0.035, 0.035, 0.1], at: [0.57115, -1.49525, 1.80681], surface: table2}
  red8: {box: [0.035, 0.035, 0.1], at: [0.10236, 1.59386, 2.54386], surface: table4}
  green4: {box: [0.035, 0.035, 0.1], at: [0.1915, 1.50597, 0.44017], surface: table4}
  red11: {box: [0.035, 0.035, 0.1], at: [0.09505, -1.4934, 0.52], surface: table2}
  red10: {box: [0.035, 0.035, 0.1], at: [0.4613, -1.51634, 1.52067], surface: table2}
  green7: {box: [0.035, 0.035, 0.1], at: [0.40738, -1.78168, 2.76655], surface: table2}
  red5: {box: [0.035, 0.035, 0.1], at: [0.63552, -1.56943, 0.68315], surface: table2}
  red6: {box: [0.035, 0.035, 0.1], at: [-0.25907, 1.50365, -1.9382], surface: table4}
goal:
  regions:
    blue1: table3
    blue2: table3
    blue3: table3
    blue4: table3
    blue5: table3
    blue6: table3
    blue7: table3
    green1: table1
    green2: table1
    green3: table1
    green4: table1
    green5: table1
    green6: table1
    green7: table1
seeds: [0]  # the scene is fixed: every seed gives the same one (a run's planner seed seeds the pose generators)
