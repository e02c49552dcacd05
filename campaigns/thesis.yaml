# docs/experiments.md, the thesis's own controller (the thesis preset)
# beside ours on experiment 1: 50 seeds per row, as ours.
scenarios: [../scenarios/exp1.yaml]
robots: [1, 2, 3, 6, 12]
seeds: 1-50
variants:
  - {name: thesis, preset: thesis}
