# A fixed 5-object table whose target b1 stands alone near the robot: no obstruction to learn.
domain: cluttered-table-v0
name: open-table
table: {center: [1.05, 0.0], size: [0.8, 1.2], height: 0.64}
objects:
  fixed:
    - {name: b1, x: 0.78, y: 0.0, radius: 0.022, height: 0.14}
    - {name: b2, x: 1.30, y: 0.45, radius: 0.022, height: 0.14}
    - {name: b3, x: 1.30, y: -0.45, radius: 0.022, height: 0.14}
    - {name: b4, x: 1.35, y: 0.0, radius: 0.022, height: 0.14}
    - {name: b5, x: 1.10, y: 0.50, radius: 0.022, height: 0.14}
target: b1
seeds: [0]
