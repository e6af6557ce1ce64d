# expect: objects -> count: 400 objects with min_spacing
domain: cluttered-table-v0
objects: {count: 400}
