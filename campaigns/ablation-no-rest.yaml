# docs/experiments.md, the ablation table's resting row: exp2 with 8
# robots, seeds 1-10, resting switched off.
scenarios: ../scenarios/exp2.yaml
robots: [8]
seeds: 1-10
variants:
  - {name: no-rest, firmware: {rest_s: 0}}
