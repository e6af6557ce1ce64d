# expect: interface -> task_objects: unknown value `some`
problem: ../blocked_table.yaml
interface: {task_objects: some}
