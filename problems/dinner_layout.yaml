# Laying out a table for dinner (Srivastava et al. 2014, section V.C): cups and bowls go from the
# kitchen table to their place settings on the dining table in another room. Positions are
# (forward, lateral) in metres from where the robot stands at a table, lateral positive to its left.
domain: dinner-layout-v0
name: dinner_layout
pairs: 2                   # cup/bowl pairs (1-6); or [min, max] drawn per seed (at most one per setting)
room_distance: 3.0         # metres between the two tables' centres
move_cost: 20              # cost of a move between the rooms (picking or placing costs 1, across 3)
tables: {size: [0.6, 1.6], height: 0.55}   # both tables: (forward, lateral) extent, top height
tray:
  size: [0.30, 0.46]       # (forward, lateral); it lies in the middle of the kitchen table
  forward: 0.52            # its centre, from the robot's stance
  slots: 2                 # stacks side by side on it
pieces:
  cup: {diameter: [0.056, 0.062], height: [0.08, 0.09]}    # taken from above: the gripper opens 8 cm
  bowl: {diameter: [0.115, 0.125], height: [0.05, 0.06]}   # hollow, taken by the rim
  forward: [0.26, 0.62]    # where pieces start: forward range, and |lateral| range either side
  lateral: [0.28, 0.62]    #   of the tray, within the near hand's reach
  min_gap: 0.03            # between neighbouring pieces
settings:                  # bowl positions at the dining table, one per pair; each cup goes behind
  - [0.34, 0.36]
  - [0.34, -0.36]
  - [0.34, 0.54]
  - [0.34, -0.54]
  - [0.30, 0.68]           # a fifth and sixth pair at the table's ends
  - [0.30, -0.68]
cup_offset: 0.17           # how far behind its bowl a cup is set
random_names: true         # so that the task planner cannot favour a stacking order by name
seeds: [0, 1, 2, 3, 4]
