# docs/experiments.md, exp3 with 2 of 16 robots dying at random times
# (scenarios/exp3-faults.yaml): the default firmware, 50 seeds.
scenarios: [../scenarios/exp3-faults.yaml]
robots: [16]
seeds: 1-50
