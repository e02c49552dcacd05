# docs/experiments.md, the thesis's own controller (the thesis preset)
# beside ours on experiments 1 and 2: 10 seeds per row.
scenarios: [../scenarios/exp1.yaml]
robots: [1, 2, 3, 6, 12]
seeds: 1-10
variants:
  - {name: thesis, preset: thesis}
