# expect: limits -> time_s
problem: ../blocked_table.yaml
limits: {time_s: .inf}
