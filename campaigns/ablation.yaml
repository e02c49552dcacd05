# docs/experiments.md, the ablation table: each of issue #10's defaults
# switched off alone (and the ones off by default switched on alone), on
# exp2 with 8 robots, seeds 1-50, beside the default on the same seeds.
# The default's runs are exp2.yaml's 8-robot runs, bit for bit.
#   ./sil_campaign run campaigns/ablation.yaml --out results/ablation
#   ./sil_campaign ablation results/ablation --figure ablation.png
scenarios: ../scenarios/exp2.yaml
robots: [8]
seeds: 1-50
variants:
  - {name: default}
  - {name: no-lead, firmware: {lead_s: 0}}
  - {name: no-guide-stall, firmware: {guide_stall_s: 0}}
  - {name: no-check-unsure, firmware: {check_unsure_robot_m: 0}}
  - {name: no-check-backoff, firmware: {check_backoff_s: 0}}
  - {name: no-goal-beside-hidden, firmware: {goal_beside_hidden: 0}}
  - {name: no-circle-to-goal, firmware: {circle_to_goal: 0}}
  - {name: no-keep-goal, firmware: {keep_goal: 0}}
  - {name: no-face-first, firmware: {face_first: 0}}
  - {name: no-search-turn, firmware: {search_turn_s: 0}}
  - {name: no-abandon-wait, firmware: {abandon_wait_s: 0}}
  - {name: follow-half, firmware: {follow_share: 0.5}}
  - {name: spacing-3.5-5, firmware: {guide_spacing_m: 3.5, guide_spacing_home_m: 5.0}}
  - {name: join-within-spacing, firmware: {join_near_m: 0}}
  - {name: no-rest, firmware: {rest_s: 0}}
  - {name: trail-repair-on, firmware: {trail_repair_s: 120}}
  - {name: push-wall-on, firmware: {push_wall_m: 0.45, push_wall_offset_rad: 0.35}}
  - {name: trail-seek-on, firmware: {trail_seek_m: 0.6, trail_pass_s: 40}}
  - {name: push-unseen-on, firmware: {push_unseen_s: 60}}
  - {name: push-goal-on, firmware: {push_goal_gain: 1.0}}
