# A first experiment: five randomized cluttered tables of 20 cylinders, target in the middle; in
# two of them the interface layer learns obstructions and replans. About a minute on two cores.
#   tampbench run configs/quickstart.yaml
experiment: quickstart
problem: ../problems/cluttered_table.yaml
problem_overrides:
  objects: {count: 20}
  target: center
instance_seeds: [0, 1, 2, 3, 4]
planner_seed: 0
task_planner: fd-lama-first       # see `tampbench list`
motion_planner: ompl-rrtconnect
limits:
  time_s: 30                      # per run
  memory_mb: 4096
  task_planner_time_s: 10
  motion_planner_iterations: 100  # one OMPL call's work (reproducible under load)
  motion_planner_time_s: 10.0     # its backstop
interface:
  max_traj_count: 5               # MaxTrajCount of Alg. 1
  max_refine_attempts: 60         # motion refinements per TryRefine call
  samples_per_reference: 4        # values a pose generator draws per reference
