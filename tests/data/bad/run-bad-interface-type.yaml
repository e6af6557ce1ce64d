# expect: interface -> merge_moves: expected a boolean
problem: ../blocked_table.yaml
interface: {merge_moves: 3}
