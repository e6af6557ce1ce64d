# Non-monotonic rearrangement (Lagriffoul et al., "Platform-independent benchmarks for task and
# motion planning", RA-L 2018): a table against a wall, reached from the aisle in front only. Green
# objects start in front and must go to goals in a row at the back; red objects stand at their own
# goals in a row in front of it, `blocked` of them right in front of a green goal: those must leave
# their goal and come back. An instance is a pure function of this spec and a seed.
domain: rearrangement-v0
name: rearrangement
table:
  center: [0.95, 0.0]     # x, y of the table's centre (m); its far edge stands against a wall
  size: [0.6, 1.2]        # depth (x) and length (y) of the table (m)
  height: 0.64            # height of the top surface (m)
objects:
  green: 2                # objects that travel to goals in the back row
  red: 2                  # objects that start at their goals
  blocked: 2              # red objects right in front of a green goal (at most min(green, red))
  radius: [0.02, 0.026]   # cylinder radius range (m); the gripper opens to 8 cm
  height: [0.12, 0.16]    # cylinder height range (m)
  min_spacing: 0.1        # minimum centre-to-centre distance of the random start places (m)
rows:
  slot_spacing: 0.13      # between neighbouring goals of the back row (m)
  row_gap: 0.11           # between the back row and the red row in front of it (m)
  back_margin: 0.08       # between the back row and the wall (m)
goal_tolerance: 0.01      # an object within this distance of its goal is at it (m)
robot_start: [0.15, 0.0, 0.0]  # base x, y, yaw, in the aisle
seeds: [0, 1, 2, 3, 4]
