# rearrangement_20: converted from caelan/pybullet-planning, problems/json/rearrangement_20.json (commit d536384; MIT (Copyright (c) 2019 Caelan Garrett))
# by `tampbench import pybullet-planning`. The robot is tampbench's (a holonomic base with two
# Panda arms, side grasps) standing where the file's PR2 stands.
# Approximations:
#   - `floorwalls`: its floor slab left out (the robot stands on z = 0)
domain: tabletop-v0
name: rearrangement  # the family's name: a report plots its files against their number of objects
source:
  repository: caelan/pybullet-planning
  path: problems/json/rearrangement_20.json
  commit: d536384dca2c890bbbdb5c14f07a3b7580201d8a
  licence: MIT (Copyright (c) 2019 Caelan Garrett)
  sha256: e6b7d00817972bf83d93bb8f3def59d55d5bc922c879ac883c80c03adfd2e396
approximations:
  - "`floorwalls`: its floor slab left out (the robot stands on z = 0)"
robot_start: [-1.5, 0.0, 0.0]  # base x, y, yaw (m, m, rad)
surfaces:  # table tops: centre x, y, sides along x and y, top height (m)
  table: {center: [0.0, 0.0], size: [0.48, 1.6], height: 0.7}
regions: {}
obstacles:  # fixed: boxes [half x, y, z, centre x, y, z, yaw], cylinders [r, h, x, y, z, yaw]
  floorwalls:
    boxes:
      - [2.5, 0.01, 0.2, 0.0, -2.5, 0.2, 0.0]
      - [2.5, 0.01, 0.2, 0.0, 2.5, 0.2, 0.0]
      - [0.01, 2.5, 0.2, 2.5, 0.0, 0.2, 0.0]
      - [0.01, 2.5, 0.2, -2.5, 0.0, 0.2, 0.0]
  table:
    boxes:
      - [0.24, 0.8, 0.35, 0.0, 0.0, 0.35, 0.0]
objects:  # movable, on a surface: box [half x, y, z] or cylinder [r, h]; at [x, y, yaw]
  block1-0: {box: [0.06, 0.02, 0.04], at: [0.17968, -0.335, -0.65082], surface: table}
  block1-3: {box: [0.06, 0.02, 0.04], at: [-0.02382, -0.24975, -0.81158], surface: table}
  block0-1: {box: [0.06, 0.02, 0.04], at: [-0.15343, 0.71787, -2.71902], surface: table}
  block1-6: {box: [0.06, 0.02, 0.04], at: [0.07867, -0.15203, -2.81037], surface: table}
  block0-6: {box: [0.06, 0.02, 0.04], at: [-0.03952, 0.41471, 0.14508], surface: table}
  block0-5: {box: [0.06, 0.02, 0.04], at: [0.14611, -0.74433, 0.00296], surface: table}
  block0-0: {box: [0.06, 0.02, 0.04], at: [0.20127, -0.45933, -1.63237], surface: table}
  block0-9: {box: [0.06, 0.02, 0.04], at: [-0.05546, 0.0747, 0.69544], surface: table}
  block0-2: {box: [0.06, 0.02, 0.04], at: [0.06545, 0.67919, 2.07921], surface: table}
  block1-8: {box: [0.06, 0.02, 0.04], at: [0.16664, 0.73499, -1.73098], surface: table}
  block1-2: {box: [0.06, 0.02, 0.04], at: [0.0641, 0.28924, 3.01413], surface: table}
  block1-9: {box: [0.06, 0.02, 0.04], at: [-0.06083, -0.38308, -2.88236], surface: table}
  block1-1: {box: [0.06, 0.02, 0.04], at: [-0.13912, -0.5697, 0.723], surface: table}
  block0-3: {box: [0.06, 0.02, 0.04], at: [-0.01893, 0.02537, -2.66039], surface: table}
  block1-4: {box: [0.06, 0.02, 0.04], at: [0.0005, -0.56559, -2.45809], surface: table}
  block1-5: {box: [0.06, 0.02, 0.04], at: [-0.21285, -0.38097, -1.55465], surface: table}
  block0-7: {box: [0.06, 0.02, 0.04], at: [-0.03906, 0.2818, 1.46523], surface: table}
  block0-4: {box: [0.06, 0.02, 0.04], at: [0.01676, -0.03066, -2.92246], surface: table}
  block0-8: {box: [0.06, 0.02, 0.04], at: [0.02142, 0.58287, 2.80114], surface: table}
  block1-7: {box: [0.06, 0.02, 0.04], at: [-0.05771, -0.11559, -2.8932], surface: table}
goal:
  regions: {}
  poses:  # the object's centre x, y and its yaw at the end (m, m, rad)
    block0-0: [-0.12, -0.72, 0.0]
    block0-1: [-0.12, -0.56, 0.0]
    block0-2: [-0.12, -0.4, 0.0]
    block0-3: [-0.12, -0.24, 0.0]
    block0-4: [-0.12, -0.08, 0.0]
    block0-5: [-0.12, 0.08, 0.0]
    block0-6: [-0.12, 0.24, 0.0]
    block0-7: [-0.12, 0.4, 0.0]
    block0-8: [-0.12, 0.56, 0.0]
    block0-9: [-0.12, 0.72, 0.0]
    block1-0: [0.12, -0.72, 0.0]
    block1-1: [0.12, -0.56, 0.0]
    block1-2: [0.12, -0.4, 0.0]
    block1-3: [0.12, -0.24, 0.0]
    block1-4: [0.12, -0.08, 0.0]
    block1-5: [0.12, 0.08, 0.0]
    block1-6: [0.12, 0.24, 0.0]
    block1-7: [0.12, 0.4, 0.0]
    block1-8: [0.12, 0.56, 0.0]
    block1-9: [0.12, 0.72, 0.0]
seeds: [0]  # the scene is fixed: every seed gives the same one (a run's planner seed seeds the pose generators)
