# docs/experiments.md, experiments 3 and 4: 16 robots, the default
# firmware, three simulated hours a run, 50 seeds (a run takes one to two
# minutes of CPU). Robots that die: campaigns/faults.yaml.
scenarios: [../scenarios/exp3.yaml, ../scenarios/exp4.yaml]
robots: [16]
seeds: 1-50
