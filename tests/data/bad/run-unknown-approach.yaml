# expect: approach: unknown approach `no-feedbak` (did you mean `no-feedback`?)
problem: ../blocked_table.yaml
approach: no-feedbak
