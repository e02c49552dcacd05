# docs/experiments.md, ablation section: experiments 3 and 4, and 3 with
# 2 of 16 robots dying, without resting (rest_s 0), seeds 1-50, against
# the default's rows of campaigns/sixteen.yaml and campaigns/faults.yaml
# (run those too, or pass their folders to `sil_campaign compare
# --with-a`).
#   ./sil_campaign run campaigns/no-rest-sixteen.yaml --out results/no-rest-sixteen
scenarios: [../scenarios/exp3.yaml, ../scenarios/exp4.yaml, ../scenarios/exp3-faults.yaml]
robots: [16]
seeds: 1-50
variants:
  - {name: no-rest, firmware: {rest_s: 0}}
