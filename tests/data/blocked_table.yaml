# A fixed 5-object table: the target b1 stands in a ring of four cylinders, so every side grasp of
# it is obstructed and the interface layer has to learn an Obstructs fact and move a blocker.
domain: cluttered-table-v0
name: blocked-table
table: {center: [1.05, 0.0], size: [0.8, 1.2], height: 0.64}
objects:
  fixed:
    - {name: b1, x: 1.05, y: 0.0, radius: 0.022, height: 0.14}
    - {name: b2, x: 0.96, y: 0.0, radius: 0.022, height: 0.14}
    - {name: b3, x: 1.14, y: 0.0, radius: 0.022, height: 0.14}
    - {name: b4, x: 1.05, y: 0.09, radius: 0.022, height: 0.14}
    - {name: b5, x: 1.05, y: -0.09, radius: 0.022, height: 0.14}
target: b1
seeds: [0]
