# trivial_namo: converted from caelan/pybullet-planning, problems/json/trivial_namo.json (commit d536384; MIT (Copyright (c) 2019 Caelan Garrett))
# by `tampbench import pybullet-planning`. The robot is tampbench's (a holonomic base with two
# Panda arms, side grasps) standing where the file's PR2 stands.
# Approximations:
#   - `floorwalls`: its floor slab left out (the robot stands on z = 0)
domain: tabletop-v0
name: trivial_namo  # the family's name: a report plots its files against their number of objects
source:
  repository: caelan/pybullet-planning
  path: problems/json/trivial_namo.json
  commit: d536384dca2c890bbbdb5c14f07a3b7580201d8a
  licence: MIT (Copyright (c) 2019 Caelan Garrett)
  sha256: 424d8123a47a0f784c8c12db006e7c17a95512055efae7f99084db24fe9131e4
approximations:
  - "`floorwalls`: its floor slab left out (the robot stands on z = 0)"
robot_start: [-1.5, 0.0, 0.0]  # base x, y, yaw (m, m, rad)
surfaces: {}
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
      - [0.305, 0.7515, 0.02, 0.0, 0.0, 0.7479, 0.0]
    cylinders:
      - [0.02, 0.75, -0.25, 0.7, 0.3729, 1.5708]
      - [0.02, 0.75, -0.25, -0.7, 0.3729, 1.5708]
      - [0.02, 0.75, 0.25, 0.7, 0.3729, 1.5708]
      - [0.02, 0.75, 0.25, -0.7, 0.3729, 1.5708]
objects: {}
goal:
  regions: {}
  config: [1.5, 0.0, 3.14159]  # base x, y, yaw
seeds: [0]  # the scene is fixed: every seed gives the same one (a run's planner seed seeds the pose generators)
