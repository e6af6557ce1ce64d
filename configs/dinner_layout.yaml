# Laying out a table for dinner (Srivastava et al. 2014, V.C): one to three cup/bowl pairs,
# cost-optimal task planning with Fast Downward's seq-opt-lmcut.
#   tampbench run configs/dinner_layout.yaml
experiment: dinner_layout
problem: ../problems/dinner_layout.yaml
problem_overrides: {pairs: [1, 3]}   # drawn per seed
instance_seeds: [0, 5, 3]   # one, two and three pairs
planner_seed: 0
task_planner: fd-seq-opt-lmcut
motion_planner: ompl-rrtconnect
limits:
  time_s: 120
  memory_mb: 4096
  task_planner_time_s: 60
  motion_planner_iterations: 100  # one OMPL call's work (reproducible under load)
  motion_planner_time_s: 10.0     # its backstop
interface:
  max_traj_count: 5
  max_refine_attempts: 200
  samples_per_reference: 3
