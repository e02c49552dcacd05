# docs/experiments.md, experiments 3 and 4 and the robots that die, with
# the thesis's own controller (the thesis preset): 16 robots, 50 seeds, as ours
# (most runs last the whole three simulated hours).
#   ./sil_campaign run campaigns/thesis-sixteen.yaml --out results/thesis-sixteen
scenarios: [../scenarios/exp3.yaml, ../scenarios/exp4.yaml, ../scenarios/exp3-faults.yaml]
robots: [16]
seeds: 1-50
variants:
  - {name: thesis, preset: thesis}
