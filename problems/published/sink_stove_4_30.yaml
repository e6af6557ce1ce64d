# sink_stove_4_30: converted from caelan/pybullet-planning, problems/json/sink_stove_4_30.json (commit d536384; MIT (Copyright (c) 2019 Caelan Garrett))
# by `tampbench import pybullet-planning`. The robot is tampbench's (a holonomic base with two
# Panda arms, side grasps) standing where the file's PR2 stands.
# Approximations:
#   - `floorwalls`: its floor slab left out (the robot stands on z = 0)
#   - `blue0` narrowed from 7.1 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `blue1` narrowed from 7.1 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `green0` narrowed from 7.1 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `green1` narrowed from 7.1 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `red0` narrowed from 7.1 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `red1` narrowed from 7.1 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `red2` narrowed from 7.1 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `red3` narrowed from 7.1 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `red4` narrowed from 7.1 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `red5` narrowed from 7.1 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `red6` narrowed from 7.1 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `red7` narrowed from 7.1 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `red8` narrowed from 7.1 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `red9` narrowed from 7.1 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `red10` narrowed from 7.1 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `red11` narrowed from 7.1 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `red12` narrowed from 7.1 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `red13` narrowed from 7.1 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `red14` narrowed from 7.1 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `red15` narrowed from 7.1 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `red16` narrowed from 7.1 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `red17` narrowed from 7.1 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `red18` narrowed from 7.1 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `red19` narrowed from 7.1 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `red20` narrowed from 7.1 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `red21` narrowed from 7.1 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `red22` narrowed from 7.1 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `red23` narrowed from 7.1 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `red24` narrowed from 7.1 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `red25` narrowed from 7.1 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `red26` narrowed from 7.1 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `red27` narrowed from 7.1 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `red28` narrowed from 7.1 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
#   - `red29` narrowed from 7.1 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)
domain: tabletop-v0
name: sink_stove  # the family's name: a report plots its files against their number of objects
source:
  repository: caelan/pybullet-planning
  path: problems/json/sink_stove_4_30.json
  commit: d536384dca2c890bbbdb5c14f07a3b7580201d8a
  licence: MIT (Copyright (c) 2019 Caelan Garrett)
  sha256: 0decba21d3948ad210cae4e408e9445c5a92570a80f06562e920c937d26cfb5a
approximations:
  - "`floorwalls`: its floor slab left out (the robot stands on z = 0)"
  - "`blue0` narrowed from 7.1 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`blue1` narrowed from 7.1 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`green0` narrowed from 7.1 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`green1` narrowed from 7.1 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`red0` narrowed from 7.1 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`red1` narrowed from 7.1 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`red2` narrowed from 7.1 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`red3` narrowed from 7.1 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`red4` narrowed from 7.1 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`red5` narrowed from 7.1 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`red6` narrowed from 7.1 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`red7` narrowed from 7.1 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`red8` narrowed from 7.1 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`red9` narrowed from 7.1 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`red10` narrowed from 7.1 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`red11` narrowed from 7.1 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`red12` narrowed from 7.1 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`red13` narrowed from 7.1 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`red14` narrowed from 7.1 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`red15` narrowed from 7.1 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`red16` narrowed from 7.1 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`red17` narrowed from 7.1 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`red18` narrowed from 7.1 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`red19` narrowed from 7.1 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`red20` narrowed from 7.1 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`red21` narrowed from 7.1 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`red22` narrowed from 7.1 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`red23` narrowed from 7.1 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`red24` narrowed from 7.1 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`red25` narrowed from 7.1 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`red26` narrowed from 7.1 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`red27` narrowed from 7.1 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`red28` narrowed from 7.1 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
  - "`red29` narrowed from 7.1 x 5.0 cm: each side of up to 11.0 cm to 7.0 cm, what the gripper closes on (the PR2's opens wider)"
robot_start: [0.0, 0.0, 0.0]  # base x, y, yaw (m, m, rad)
surfaces:  # table tops: centre x, y, sides along x and y, top height (m)
  table1: {center: [2, 0.0], size: [0.61, 1.503], height: 0.77}
  table2: {center: [-2, 0.0], size: [0.61, 1.503], height: 0.77}
  sink1: {center: [-0.5, 2], size: [0.6, 0.6], height: 0.8, kind: sink}
  stove1: {center: [0.5, 2], size: [0.6, 0.6], height: 0.8, kind: stove}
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
      - [0.305, 0.7515, 0.385, 2, 0.0, 0.385, 0.0]
  table2:
    boxes:
      - [0.305, 0.7515, 0.385, -2, 0.0, 0.385, 0.0]
  sink1:
    boxes:
      - [0.3, 0.3, 0.4, -0.5, 2, 0.4, 0.0]
  stove1:
    boxes:
      - [0.3, 0.3, 0.4, 0.5, 2, 0.4, 0.0]
objects:  # movable, on a surface: box [half x, y, z] or cylinder [r, h]; at [x, y, yaw]
  blue0: {box: [0.035, 0.025, 0.075], at: [2.24156, 0.35955, 1.06855], surface: table1}
  blue1: {box: [0.035, 0.025, 0.075], at: [2.02435, -0.59165, 0.07217], surface: table1}
  green0: {box: [0.035, 0.025, 0.075], at: [-1.77234, -0.27357, -2.96642], surface: table2}
  green1: {box: [0.035, 0.025, 0.075], at: [-2.21142, 0.25303, 2.70262], surface: table2}
  red0: {box: [0.035, 0.025, 0.075], at: [-0.56694, 1.93289, 1.11278], surface: sink1}
  red1: {box: [0.035, 0.025, 0.075], at: [-0.73321, 1.83052, -0.76571], surface: sink1}
  red2: {box: [0.035, 0.025, 0.075], at: [-0.24331, 2.0455, -1.56087], surface: sink1}
  red3: {box: [0.035, 0.025, 0.075], at: [-0.73212, 2.20524, -0.21317], surface: sink1}
  red4: {box: [0.035, 0.025, 0.075], at: [-0.51638, 2.23893, -2.72254], surface: sink1}
  red5: {box: [0.035, 0.025, 0.075], at: [0.67511, 1.98065, -0.64793], surface: stove1}
  red6: {box: [0.035, 0.025, 0.075], at: [0.52188, 2.2146, 1.50048], surface: stove1}
  red7: {box: [0.035, 0.025, 0.075], at: [0.29615, 2.21493, -0.52645], surface: stove1}
  red8: {box: [0.035, 0.025, 0.075], at: [0.62073, 1.77983, 0.51662], surface: stove1}
  red9: {box: [0.035, 0.025, 0.075], at: [0.37008, 1.94863, -1.53716], surface: stove1}
  red10: {box: [0.035, 0.025, 0.075], at: [-1.94919, -0.58085, 1.42273], surface: table2}
  red11: {box: [0.035, 0.025, 0.075], at: [2.02363, 0.25852, -2.64873], surface: table1}
  red12: {box: [0.035, 0.025, 0.075], at: [1.96607, -0.38985, -2.21385], surface: table1}
  red13: {box: [0.035, 0.025, 0.075], at: [2.12896, 0.51171, 1.68058], surface: table1}
  red14: {box: [0.035, 0.025, 0.075], at: [-1.96598, 0.23069, 0.22311], surface: table2}
  red15: {box: [0.035, 0.025, 0.075], at: [1.77128, -0.59176, -0.05013], surface: table1}
  red16: {box: [0.035, 0.025, 0.075], at: [2.04458, 0.65781, 2.66839], surface: table1}
  red17: {box: [0.035, 0.025, 0.075], at: [1.88096, 0.19376, -2.99126], surface: table1}
  red18: {box: [0.035, 0.025, 0.075], at: [1.78389, 0.01659, -0.06634], surface: table1}
  red19: {box: [0.035, 0.025, 0.075], at: [-2.19165, -0.60101, -1.78526], surface: table2}
  red20: {box: [0.035, 0.025, 0.075], at: [-2.24334, -0.45449, -2.32099], surface: table2}
  red21: {box: [0.035, 0.025, 0.075], at: [-2.12487, 0.69039, 0.11246], surface: table2}
  red22: {box: [0.035, 0.025, 0.075], at: [1.78846, 0.39669, -2.69285], surface: table1}
  red23: {box: [0.035, 0.025, 0.075], at: [-2.01439, -0.19865, 1.39256], surface: table2}
  red24: {box: [0.035, 0.025, 0.075], at: [1.89806, -0.6245, 0.81985], surface: table1}
  red25: {box: [0.035, 0.025, 0.075], at: [-1.79422, 0.38883, -3.13207], surface: table2}
  red26: {box: [0.035, 0.025, 0.075], at: [-2.23815, 0.10882, -0.03956], surface: table2}
  red27: {box: [0.035, 0.025, 0.075], at: [2.12077, 0.35202, -2.87637], surface: table1}
  red28: {box: [0.035, 0.025, 0.075], at: [-1.81969, 0.59856, 0.60151], surface: table2}
  red29: {box: [0.035, 0.025, 0.075], at: [2.11358, -0.1767, 1.87525], surface: table1}
goal:
  regions: {}
  poses:  # the object's centre x, y and its yaw at the end (m, m, rad)
    blue0: [2.24156, 0.35955, 1.06855]  # where it starts
    blue1: [2.02435, -0.59165, 0.07217]  # where it starts
    green0: [-1.77234, -0.27357, -2.96642]  # where it starts
    green1: [-2.21142, 0.25303, 2.70262]  # where it starts
  cleaned: [blue0, blue1]  # put down on a sink
  cooked: [green0, green1]  # put down on a stove once cleaned
seeds: [0]  # the scene is fixed: every seed gives the same one (a run's planner seed seeds the pose generators)
