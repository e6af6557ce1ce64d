# The dinner layout with one to three pairs, LM-cut against iPDB (both cost-optimal), three seeds
# each (18 runs, a few minutes on 2 cores):
#   tampbench sweep configs/sweep-dinner.yaml && tampbench report results/sweep-dinner
sweep: sweep-dinner
problems:
  - file: ../problems/dinner_layout.yaml
    parameters:
      pairs: [1, 2, 3]
task_planners: [fd-seq-opt-lmcut, fd-seq-opt-ipdb]
motion_planners: [ompl-rrtconnect]
instance_seeds: [0, 1, 2]
planner_seeds: [0]
limits: {time_s: 120, task_planner_time_s: 60}
