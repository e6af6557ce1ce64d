experiment: open
problem: open_table.yaml
instance_seeds: [0]
limits: {time_s: 60}
