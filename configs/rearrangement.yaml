# Non-monotonic rearrangement (Lagriffoul et al. 2018): two green objects to goals at the back of a
# table against a wall, each behind a red object that must leave its goal and come back.
#   tampbench run configs/rearrangement.yaml
experiment: rearrangement
problem: ../problems/rearrangement.yaml
instance_seeds: [0, 1, 2, 3, 4]
planner_seed: 0
task_planner: lapkt-bfws              # its plans grow less than LAMA's from replan to replan (docs/benchmarks.md)
motion_planner: ompl-rrtconnect
limits:
  time_s: 60
  memory_mb: 4096
  task_planner_time_s: 10
  motion_planner_iterations: 100  # one OMPL call's work (reproducible under load)
  motion_planner_time_s: 10.0     # its backstop
interface:
  max_traj_count: 5
  max_refine_attempts: 60
  samples_per_reference: 4
