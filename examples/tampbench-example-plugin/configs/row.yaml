experiment: example-row
problem: ../problems/row.yaml
task_planner: example-fd-lazy-greedy
instance_seeds: [0]
limits: {time_s: 60}
