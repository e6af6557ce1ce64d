# expect: limits -> time_s
problem: ../blocked_table.yaml
limits: {time_s: 1.0e+15}
