# docs/experiments.md, experiment 1: OBP in the open arena, the default
# firmware, 50 seeds per robot count.
#   ./sil_campaign run campaigns/exp1.yaml --out results/exp1
scenarios: ../scenarios/exp1.yaml
robots: [1, 2, 3, 6, 12]
seeds: 1-50
