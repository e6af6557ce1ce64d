# expect: robot_start: (9.0, 0.0) lies outside where the base may go
domain: cluttered-table-v0
robot_start: [9.0, 0.0, 0.0]
