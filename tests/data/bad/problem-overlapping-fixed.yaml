# expect: objects -> fixed[1]: objects `a` and `b` overlap
domain: cluttered-table-v0
objects: {fixed: [{name: a, x: 1.0, y: 0.0}, {name: b, x: 1.01, y: 0.0}]}
