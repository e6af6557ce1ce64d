# expect: objects -> fixed[1]: the goal of `o2` at (2.0, 0.0) is not on the table
domain: rearrangement-v0
name: goal-off-table
objects:
  fixed:
    - {name: o1, start: [0.8, 0.1], goal: [1.17, 0.0]}
    - {name: o2, start: [0.8, -0.2], goal: [2.0, 0.0]}
