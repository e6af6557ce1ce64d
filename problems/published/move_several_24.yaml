# move_several_24: converted from caelan/pybullet-planning, problems/json/move_several_24.json (commit d536384; MIT (Copyright (c) 2019 Caelan Garrett))
# by `tampbench import pybullet-planning`. The robot is tampbench's (a holonomic base with two
# Panda arms, side grasps) standing where the file's PR2 stands.
# Approximations:
#   - `floorwalls`: its floor slab left out (the robot stands on z = 0)
domain: tabletop-v0
name: move_several  # the family's name: a report plots its files against their number of objects
source:
  repository: caelan/pybullet-planning
  path: problems/json/move_several_24.json
  commit: d536384dca2c890bbbdb5c14f07a3b7580201d8a
  licence: MIT (Copyright (c) 2019 Caelan Garrett)
  sha256: 5c06538f97b2685550f71041ef0ed57290ddef65eab36fe35618b94f72ce3d0d
approximations:
  - "`floorwalls`: its floor slab left out (the robot stands on z = 0)"
robot_start: [-1.5, 0.0, 0.0]  # base x, y, yaw (m, m, rad)
surfaces:  # table tops: centre x, y, sides along x and y, top height (m)
  table1: {center: [0.0, 0.0], size: [0.85, 0.85], height: 0.7}
  table2: {center: [1.5, 0.0], size: [0.85, 0.85], height: 0.7}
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
      - [0.425, 0.425, 0.35, 0.0, 0.0, 0.35, 0.0]
  table2:
    boxes:
      - [0.425, 0.425, 0.35, 1.5, 0.0, 0.35, 0.0]
objects:  # movable, on a surface: box [half x, y, z] or cylinder [r, h]; at [x, y, yaw]
  blue: {box: [0.035, 0.035, 0.1], at: [0.0, 0.0, 0.0], surface: table1}
  red5: {box: [0.035, 0.035, 0.1], at: [0.1352, 0.32407, -0.5723], surface: table1}
  red24: {box: [0.035, 0.035, 0.1], at: [-0.36265, -0.266, 3.05593], surface: table1}
  red10: {box: [0.035, 0.035, 0.1], at: [-0.01151, -0.12614, -1.62888], surface: table1}
  red16: {box: [0.035, 0.035, 0.1], at: [-0.23797, 0.0651, -0.96168], surface: table1}
  red23: {box: [0.035, 0.035, 0.1], at: [-0.11533, 0.33486, 3.06239], surface: table1}
  red20: {box: [0.035, 0.035, 0.1], at: [-0.35422, 0.25909, 2.66096], surface: table1}
  red22: {box: [0.035, 0.035, 0.1], at: [-0.2261, -0.3533, 0.49113], surface: table1}
  red2: {box: [0.035, 0.035, 0.1], at: [-0.15086, -0.03182, -0.63798], surface: table1}
  red9: {box: [0.035, 0.035, 0.1], at: [-0.12201, -0.32425, 0.74124], surface: table1}
  red21: {box: [0.035, 0.035, 0.1], at: [0.21528, 0.04437, -1.90107], surface: table1}
  red3: {box: [0.035, 0.035, 0.1], at: [0.25905, 0.3196, -1.4444], surface: table1}
  red19: {box: [0.035, 0.035, 0.1], at: [0.02009, 0.2794, -3.00838], surface: table1}
  red6: {box: [0.035, 0.035, 0.1], at: [0.30112, -0.05246, 0.69577], surface: table1}
  red7: {box: [0.035, 0.035, 0.1], at: [0.21173, -0.22749, -1.04997], surface: table1}
  red4: {box: [0.035, 0.035, 0.1], at: [0.36406, -0.28518, 0.8909], surface: table1}
  red11: {box: [0.035, 0.035, 0.1], at: [0.23843, -0.33646, -0.41965], surface: table1}
  red18: {box: [0.035, 0.035, 0.1], at: [0.37362, 0.23343, -2.03264], surface: table1}
  red12: {box: [0.035, 0.035, 0.1], at: [0.11851, -0.10137, -0.71014], surface: table1}
  red8: {box: [0.035, 0.035, 0.1], at: [-0.29139, -0.175, 2.61161], surface: table1}
  red17: {box: [0.035, 0.035, 0.1], at: [0.02671, -0.34199, 0.36172], surface: table1}
  red15: {box: [0.035, 0.035, 0.1], at: [0.33885, 0.11404, 0.75173], surface: table1}
  red13: {box: [0.035, 0.035, 0.1], at: [0.10621, 0.19044, 0.83914], surface: table1}
  red1: {box: [0.035, 0.035, 0.1], at: [-0.2638, 0.33716, 1.73174], surface: table1}
  red14: {box: [0.035, 0.035, 0.1], at: [-0.11823, 0.24924, 0.69051], surface: table1}
goal:
  regions:
    blue: table2
seeds: [0]  # the scene is fixed: every seed gives the same one (a run's planner seed seeds the pose generators)
