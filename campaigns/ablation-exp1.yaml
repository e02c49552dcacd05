# docs/experiments.md, the ablation table's exp1 columns: one robot alone
# (where the Push Mode changes matter most), seeds 1-50.
#   ./sil_campaign ablation results/ablation-exp1
scenarios: ../scenarios/exp1.yaml
robots: [1]
seeds: 1-50
variants:
  - {name: default}
  - {name: no-lead, firmware: {lead_s: 0}}
  - {name: no-check-unsure, firmware: {check_unsure_robot_m: 0}}
  - {name: no-check-backoff, firmware: {check_backoff_s: 0}}
  - {name: no-goal-beside-hidden, firmware: {goal_beside_hidden: 0}}
  - {name: no-circle-to-goal, firmware: {circle_to_goal: 0}}
  - {name: no-keep-goal, firmware: {keep_goal: 0}}
  - {name: no-face-first, firmware: {face_first: 0}}
  - {name: no-search-turn, firmware: {search_turn_s: 0}}
