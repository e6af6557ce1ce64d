# expect: its aliases (`*name`) expand to more than 100,000 values
domain: cluttered-table-v0
seeds: &x0 [1, 2, 3, 4, 5, 6, 7, 8, 9]
name: &x1 [*x0, *x0, *x0, *x0, *x0, *x0, *x0, *x0, *x0]
arms: &x2 [*x1, *x1, *x1, *x1, *x1, *x1, *x1, *x1, *x1]
target: &x3 [*x2, *x2, *x2, *x2, *x2, *x2, *x2, *x2, *x2]
grasps: &x4 [*x3, *x3, *x3, *x3, *x3, *x3, *x3, *x3, *x3]
table: &x5 [*x4, *x4, *x4, *x4, *x4, *x4, *x4, *x4, *x4]
robot_start: [*x5, *x5, *x5, *x5, *x5, *x5, *x5, *x5, *x5]
