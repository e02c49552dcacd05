# docs/experiments.md, experiment 2: the L corridor, 6 and 8 robots, the
# default firmware, 50 seeds each.
scenarios: ../scenarios/exp2.yaml
robots: [6, 8]
seeds: 1-50
