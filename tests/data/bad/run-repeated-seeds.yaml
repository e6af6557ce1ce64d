# expect: instance_seeds: seeds must be distinct
problem: ../blocked_table.yaml
instance_seeds: [0, 0]
