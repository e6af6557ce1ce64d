# rearrangement_10: converted from caelan/pybullet-planning, problems/json/rearrangement_10.json (commit d536384; MIT (Copyright (c) 2019 Caelan Garrett))
# by `tampbench import pybullet-planning`. The robot is tampbench's (a holonomic base with two
# Panda arms, side grasps) standing where the file's PR2 stands.
# Approximations:
#   - `floorwalls`: its floor slab left out (the robot stands on z = 0)
domain: tabletop-v0
name: rearrangement  # the family's name: a report plots its files against their number of objects
source:
  repository: caelan/pybullet-planning
  path: problems/json/rearrangement_10.json
  commit: d536384dca2c890bbbdb5c14f07a3b7580201d8a
  licence: MIT (Copyright (c) 2019 Caelan Garrett)
  sha256: 044d8e3a3f83b956f0af0e2258e8ec296e4bcc895f9836f4dbeb8cf4d90c6582
approximations:
  - "`floorwalls`: its floor slab left out (the robot stands on z = 0)"
robot_start: [-1.5, 0.0, 0.0]  # base x, y, yaw (m, m, rad)
surfaces:  # table tops: centre x, y, sides along x and y, top height (m)
  table: {center: [0.0, 0.0], size: [0.48, 0.8], height: 0.7}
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
      - [0.24, 0.4, 0.35, 0.0, 0.0, 0.35, 0.0]
objects:  # movable, on a surface: box [half x, y, z] or cylinder [r, h]; at [x, y, yaw]
  block0-0: {box: [0.06, 0.02, 0.04], at: [-0.11683, -0.13673, -2.97673], surface: table}
  block1-0: {box: [0.06, 0.02, 0.04], at: [-0.00139, 0.18505, 2.59158], surface: table}
  block1-3: {box: [0.06, 0.02, 0.04], at: [0.15245, 0.24066, 0.92403], surface: table}
  block1-4: {box: [0.06, 0.02, 0.04], at: [-0.06399, 0.25833, -0.16293], surface: table}
  block0-2: {box: [0.06, 0.02, 0.04], at: [0.05243, 0.09784, 0.14987], surface: table}
  block1-1: {box: [0.06, 0.02, 0.04], at: [-0.1003, 0.10554, 1.18815], surface: table}
  block0-3: {box: [0.06, 0.02, 0.04], at: [-0.04274, 0.03677, -1.45266], surface: table}
  block1-2: {box: [0.06, 0.02, 0.04], at: [-0.00826, -0.07708, 0.38665], surface: table}
  block0-4: {box: [0.06, 0.02, 0.04], at: [-0.14796, 0.22935, 1.91689], surface: table}
  block0-1: {box: [0.06, 0.02, 0.04], at: [0.11339, -0.33709, -2.45899], surface: table}
goal:
  regions: {}
  poses:  # the object's centre x, y and its yaw at the end (m, m, rad)
    block0-0: [-0.12, -0.32, 0.0]
    block0-1: [-0.12, -0.16, 0.0]
    block0-2: [-0.12, 0.0, 0.0]
    block0-3: [-0.12, 0.16, 0.0]
    block0-4: [-0.12, 0.32, 0.0]
    block1-0: [0.12, -0.32, 0.0]
    block1-1: [0.12, -0.16, 0.0]
    block1-2: [0.12, 0.0, 0.0]
    block1-3: [0.12, 0.16, 0.0]
    block1-4: [0.12, 0.32, 0.0]
seeds: [0]  # the scene is fixed: every seed gives the same one (a run's planner seed seeds the pose generators)
