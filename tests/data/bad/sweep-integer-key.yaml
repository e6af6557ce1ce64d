# expect: problem_parameters
problems: [../blocked_table.yaml]
problem_parameters: {1: [2, 3]}
