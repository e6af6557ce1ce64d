# A row of cylinders; the last one, farthest from the robot, is the target.
domain: example-row-v0
count: 3
seeds: [0, 1]
