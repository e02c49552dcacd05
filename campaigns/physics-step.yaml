# docs/performance.md, "A coarser physics step": experiments 3 and 4 with
# physics at 10 ms (the scenarios' own step) and at 25 ms, the default
# firmware, 50 seeds each. Compare them run by run:
#   sil_campaign compare DIR DIR --variant-a default --variant-b step25 --figure pairs.png
scenarios: [../scenarios/exp3.yaml, ../scenarios/exp4.yaml]
robots: [16]
seeds: 1-50
variants:
  - {name: default}
  - {name: step25, sim: {physics_step_s: 0.025}}
