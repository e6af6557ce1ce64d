# expect: objects -> radius: objects must be thinner than the gripper
domain: cluttered-table-v0
objects: {radius: 0.05}
