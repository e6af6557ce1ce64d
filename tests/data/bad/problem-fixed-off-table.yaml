# expect: objects -> fixed[0]: object `a` at (3.0, 0.0) is not on the table
domain: cluttered-table-v0
objects: {fixed: [{name: a, x: 3.0, y: 0.0}]}
