# expect: objects -> fixed[0] -> start: missing (expected a list)
domain: rearrangement-v0
name: no-start
objects:
  fixed:
    - {name: o1, goal: [1.17, 0.0]}
