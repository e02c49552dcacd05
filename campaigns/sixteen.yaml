# docs/experiments.md, experiments 3 and 4 and exp3 with 2 of 16 robots
# dying at random times: 16 robots, the default firmware. Three simulated
# hours a run; 10 seeds (each run takes one to two minutes of CPU).
scenarios: [../scenarios/exp3.yaml, ../scenarios/exp4.yaml, ../scenarios/exp3-faults.yaml]
robots: [16]
seeds: 1-10
