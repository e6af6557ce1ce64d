# expect: problem: file not found
problem: ../no_such_table.yaml
