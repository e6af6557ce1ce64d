# expect: robot_start: (1.0, 0.1): the base would stand in the table
domain: cluttered-table-v0
robot_start: [1.0, 0.1, 0.0]
