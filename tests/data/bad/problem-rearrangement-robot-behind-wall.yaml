# expect: robot_start: (1.5, 0.0) lies outside the aisle where the base may go
domain: rearrangement-v0
name: behind-the-wall
robot_start: [1.5, 0.0, 0.0]
