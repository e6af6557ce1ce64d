# rearrangement_18: converted from caelan/pybullet-planning, problems/json/rearrangement_18.json (commit d536384; MIT (Copyright (c) 2019 Caelan Garrett))
# by `tampbench import pybullet-planning`. The robot is tampbench's (a holonomic base with two
# Panda arms, side grasps) standing where the file's PR2 stands.
# Approximations:
#   - `floorwalls`: its floor slab left out (the robot stands on z = 0)
domain: tabletop-v0
name: rearrangement  # the family's name: a report plots its files against their number of objects
source:
  repository: caelan/pybullet-planning
  path: problems/json/rearrangement_18.json
  commit: d536384dca2c890bbbdb5c14f07a3b7580201d8a
  licence: MIT (Copyright (c) 2019 Caelan Garrett)
  sha256: e4d198ef2a54385ab3e19c0442857f605c2386c1493826cf3caced48e862eecd
approximations:
  - "`floorwalls`: its floor slab left out (the robot stands on z = 0)"
robot_start: [-1.5, 0.0, 0.0]  # base x, y, yaw (m, m, rad)
surfaces:  # table tops: centre x, y, sides along x and y, top height (m)
  table: {center: [0.0, 0.0], size: [0.48, 1.44], height: 0.7}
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
      - [0.24, 0.72, 0.35, 0.0, 0.0, 0.35, 0.0]
objects:  # movable, on a surface: box [half x, y, z] or cylinder [r, h]; at [x, y, yaw]
  block1-8: {box: [0.06, 0.02, 0.04], at: [0.10366, -0.34772, 2.62235], surface: table}
  block1-3: {box: [0.06, 0.02, 0.04], at: [0.01173, -0.08499, -2.50885], surface: table}
  block1-1: {box: [0.06, 0.02, 0.04], at: [0.04471, 0.04701, 2.10822], surface: table}
  block0-0: {box: [0.06, 0.02, 0.04], at: [-0.1045, -0.55314, -2.50356], surface: table}
  block0-8: {box: [0.06, 0.02, 0.04], at: [0.1596, 0.55444, 1.84904], surface: table}
  block1-5: {box: [0.06, 0.02, 0.04], at: [-0.13735, -0.26033, -1.26425], surface: table}
  block1-0: {box: [0.06, 0.02, 0.04], at: [-0.08227, 0.62625, 2.07879], surface: table}
  block1-6: {box: [0.06, 0.02, 0.04], at: [0.03165, -0.25374, -0.15187], surface: table}
  block1-2: {box: [0.06, 0.02, 0.04], at: [-0.13596, 0.35938, -2.0753], surface: table}
  block0-1: {box: [0.06, 0.02, 0.04], at: [-0.19694, 0.44, 1.98956], surface: table}
  block1-4: {box: [0.06, 0.02, 0.04], at: [0.13914, 0.18148, 1.85052], surface: table}
  block0-6: {box: [0.06, 0.02, 0.04], at: [-0.15903, -0.17403, 0.36597], surface: table}
  block1-7: {box: [0.06, 0.02, 0.04], at: [0.17032, 0.41771, 2.46912], surface: table}
  block0-5: {box: [0.06, 0.02, 0.04], at: [-0.08985, 0.26321, -2.29299], surface: table}
  block0-2: {box: [0.06, 0.02, 0.04], at: [0.10685, -0.56681, -0.49402], surface: table}
  block0-3: {box: [0.06, 0.02, 0.04], at: [-0.16326, -0.50293, 0.16317], surface: table}
  block0-4: {box: [0.06, 0.02, 0.04], at: [-0.15977, 0.00621, 1.6069], surface: table}
  block0-7: {box: [0.06, 0.02, 0.04], at: [0.14482, -0.6739, -0.19541], surface: table}
goal:
  regions: {}
  poses:  # the object's centre x, y and its yaw at the end (m, m, rad)
    block0-0: [-0.12, -0.64, 0.0]
    block0-1: [-0.12, -0.48, 0.0]
    block0-2: [-0.12, -0.32, 0.0]
    block0-3: [-0.12, -0.16, 0.0]
    block0-4: [-0.12, 0.0, 0.0]
    block0-5: [-0.12, 0.16, 0.0]
    block0-6: [-0.12, 0.32, 0.0]
    block0-7: [-0.12, 0.48, 0.0]
    block0-8: [-0.12, 0.64, 0.0]
    block1-0: [0.12, -0.64, 0.0]
    block1-1: [0.12, -0.48, 0.0]
    block1-2: [0.12, -0.32, 0.0]
    block1-3: [0.12, -0.16, 0.0]
    block1-4: [0.12, 0.0, 0.0]
    block1-5: [0.12, 0.16, 0.0]
    block1-6: [0.12, 0.32, 0.0]
    block1-7: [0.12, 0.48, 0.0]
    block1-8: [0.12, 0.64, 0.0]
seeds: [0]  # the scene is fixed: every seed gives the same one (a run's planner seed seeds the pose generators)
