# expect: the key `objects` appears twice
domain: cluttered-table-v0
objects: {count: 3}
objects: {count: 4}
