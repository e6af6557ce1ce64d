# The field's published problems: the 100 files of caelan/pybullet-planning's JSON corpus that
# `tampbench import pybullet-planning` converts (problems/published/, tabletop-v0; provenance and
# the 10 refusals in its README), once each. A report plots each family (distract, move_several,
# rearrangement, sink_stove, two_tables, separate, ...) against its number of objects.
#   tampbench sweep configs/published.yaml -j 2
#   tampbench report results/published
# One planner seed, the task planner below: docs/benchmarks.md says why it and how fd-lama-first did
# (66/100 each in one sweep at 3a10b58; lapkt-bfws solves one more of the issue's ten problems;
# 68/100 with lapkt-bfws since the base motions' clearance fix, b4d1934; 71/100 at 7e3ba9b;
# 75/100 at fd65c9d, straight legs as straight lines of the tool; 75/100 at b7959c2; 75/100 at
# 328d6a5, base draws clear of the fixed bodies; 75/100 at 022c3da, base draws only where the base
# can drive, those behind a narrow passage last; 76/100 at 372e461, a put-down to come kept clear,
# counted from that sweep and the 26 files the change can reach, re-run; organize, solved there at
# 118.7 s and out of time in a rerun, not counted; 72253fc swept whole: 77 with organize at
# 116.2 s; c3bb59c, the hand's ways on the table under each object: 76, organize out of time;
# b9be5a3 swept whole: 77, nonmonotonic_4_4 at 109.4 s, solved in 2 of that code's 4 runs;
# bfws-then-lama swept whole at 780ccae: 76, table gained and bury lost; deb21f6, a failed
# grasp's side facing every second base draw: 76, organize gained, bury and nonmonotonic_4_4 lost).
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
task_planners: [lapkt-bfws]
motion_planners: [ompl-rrtconnect]
instance_seeds: [0]                # each file is one fixed scene; the seed seeds the pose generators
planner_seeds: [0]
limits:
  time_s: 120
  memory_mb: 4096
  task_planner_time_s: 20
  motion_planner_iterations: 100   # one OMPL call's work (reproducible under load)
  motion_planner_time_s: 10.0      # its backstop
