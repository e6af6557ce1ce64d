# expect: objects -> fixed[0] -> name: must be a PDDL name
domain: cluttered-table-v0
objects: {fixed: [{name: "bé", x: 1.0, y: 0.0}]}
