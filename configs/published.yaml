# The field's published problems: the 100 files of caelan/pybullet-planning's JSON corpus that
# `tampbench import pybullet-planning` converts (problems/published/, tabletop-v0; provenance and
# the 10 refusals in its README), once each. A report plots each family (distract, move_several,
# rearrangement, sink_stove, two_tables, separate, ...) against its number of objects.
#   tampbench sweep configs/published.yaml -j 2
#   tampbench report results/published
# One planner seed, the task planner below: bfws-then-lama (LAPKT's 1-BFWS, then Fast Downward's
# lama-first where it gives up), 80/100 at a5f5a45 against lapkt-bfws's 77 in the same hour, side by
# side. Every sweep since the first (66/100 at 3a10b58 with each of lapkt-bfws and fd-lama-first):
# docs/benchmarks.md.
sweep: published
problems:
  - file: ../problems/published/blocked.yaml
  - file: ../problems/published/blocks_row.yaml
  - file: ../problems/published/bury.yaml
  - file: ../problems/published/clean.yaml
  - file: ../problems/published/cook.yaml
  - file: ../problems/published/dantam.yaml
  - file: ../problems/published/dantam2.yaml
  - file: ../problems/published/dantam_3.yaml
  - file: ../problems/published/dig.yaml
  - file: ../problems/published/dinner.yaml
  - file: ../problems/published/disconnected.yaml
  - file: ../problems/published/distract_0.yaml
  - file: ../problems/published/distract_10.yaml
  - file: ../problems/published/distract_12.yaml
  - file: ../problems/published/distract_16.yaml
  - file: ../problems/published/distract_20.yaml
  - file: ../problems/published/distract_24.yaml
  - file: ../problems/published/distract_30.yaml
  - file: ../problems/published/distract_4.yaml
  - file: ../problems/published/distract_40.yaml
  - file: ../problems/published/distract_8.yaml
  - file: ../problems/published/distractions.yaml
  - file: ../problems/published/easy_dinner.yaml
  - file: ../problems/published/exists_hold_obs_0.yaml
  - file: ../problems/published/exists_hold_obs_1.yaml
  - file: ../problems/published/exists_hold_obs_2.yaml
  - file: ../problems/published/exists_hold_obs_4.yaml
  - file: ../problems/published/exists_hold_obs_5.yaml
  - file: ../problems/published/exists_holding_1.yaml
  - file: ../problems/published/exists_holding_2.yaml
  - file: ../problems/published/exists_holding_3.yaml
  - file: ../problems/published/exists_holding_blocked.yaml
  - file: ../problems/published/exists_holding_unreachable.yaml
  - file: ../problems/published/exists_region_1.yaml
  - file: ../problems/published/invert.yaml
  - file: ../problems/published/kitchen.yaml
  - file: ../problems/published/move.yaml
  - file: ../problems/published/move_distractions.yaml
  - file: ../problems/published/move_regrasp.yaml
  - file: ../problems/published/move_several_10.yaml
  - file: ../problems/published/move_several_12.yaml
  - file: ../problems/published/move_several_14.yaml
  - file: ../problems/published/move_several_16.yaml
  - file: ../problems/published/move_several_18.yaml
  - file: ../problems/published/move_several_20.yaml
  - file: ../problems/published/move_several_24.yaml
  - file: ../problems/published/move_several_28.yaml
  - file: ../problems/published/move_several_32.yaml
  - file: ../problems/published/move_several_4.yaml
  - file: ../problems/published/move_several_8.yaml
  - file: ../problems/published/nonmonotonic_4_1.yaml
  - file: ../problems/published/nonmonotonic_4_2.yaml
  - file: ../problems/published/nonmonotonic_4_3.yaml
  - file: ../problems/published/nonmonotonic_4_4.yaml
  - file: ../problems/published/organize.yaml
  - file: ../problems/published/panel.yaml
  - file: ../problems/published/real_regrasp.yaml
  - file: ../problems/published/rearrangement_10.yaml
  - file: ../problems/published/rearrangement_12.yaml
  - file: ../problems/published/rearrangement_14.yaml
  - file: ../problems/published/rearrangement_16.yaml
  - file: ../problems/published/rearrangement_18.yaml
  - file: ../problems/published/rearrangement_20.yaml
  - file: ../problems/published/rearrangement_4.yaml
  - file: ../problems/published/rearrangement_6.yaml
  - file: ../problems/published/rearrangement_8.yaml
  - file: ../problems/published/regrasp.yaml
  - file: ../problems/published/regrasp_distractions.yaml
  - file: ../problems/published/replace.yaml
  - file: ../problems/published/separate_2.yaml
  - file: ../problems/published/separate_4.yaml
  - file: ../problems/published/separate_6.yaml
  - file: ../problems/published/separate_7.yaml
  - file: ../problems/published/shelf_arrangement.yaml
  - file: ../problems/published/simple.yaml
  - file: ../problems/published/simple2.yaml
  - file: ../problems/published/simple_holding.yaml
  - file: ../problems/published/sink_stove_2_0.yaml
  - file: ../problems/published/sink_stove_2_12.yaml
  - file: ../problems/published/sink_stove_2_16.yaml
  - file: ../problems/published/sink_stove_2_20.yaml
  - file: ../problems/published/sink_stove_2_4.yaml
  - file: ../problems/published/sink_stove_2_8.yaml
  - file: ../problems/published/sink_stove_4_0.yaml
  - file: ../problems/published/sink_stove_4_12.yaml
  - file: ../problems/published/sink_stove_4_15.yaml
  - file: ../problems/published/sink_stove_4_16.yaml
  - file: ../problems/published/sink_stove_4_20.yaml
  - file: ../problems/published/sink_stove_4_30.yaml
  - file: ../problems/published/sink_stove_4_4.yaml
  - file: ../problems/published/sink_stove_4_40.yaml
  - file: ../problems/published/sink_stove_4_8.yaml
  - file: ../problems/published/table.yaml
  - file: ../problems/published/transporter.yaml
  - file: ../problems/published/trivial_namo.yaml
  - file: ../problems/published/two_tables_1.yaml
  - file: ../problems/published/two_tables_2.yaml
  - file: ../problems/published/two_tables_3.yaml
  - file: ../problems/published/two_tables_4.yaml
  - file: ../problems/published/walls.yaml
task_planners: [bfws-then-lama]
motion_planners: [ompl-rrtconnect]
instance_seeds: [0]                # each file is one fixed scene: every instance seed gives it
planner_seeds: [0]                 # these seed the pose generators (dantam: solved at 1 of seeds 0-3)
limits:
  time_s: 120
  memory_mb: 4096
  task_planner_time_s: 20
  motion_planner_iterations: 100   # one OMPL call's work (reproducible under load)
  motion_planner_time_s: 10.0      # its backstop
