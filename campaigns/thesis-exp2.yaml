# docs/experiments.md, the thesis preset on experiment 2: 50 seeds per row, as ours.
scenarios: [../scenarios/exp2.yaml]
robots: [6, 8]
seeds: 1-50
variants:
  - {name: thesis, preset: thesis}
