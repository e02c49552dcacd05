# docs/experiments.md, the thesis preset on experiment 2: 10 seeds per row.
scenarios: [../scenarios/exp2.yaml]
robots: [6, 8]
seeds: 1-10
variants:
  - {name: thesis, preset: thesis}
