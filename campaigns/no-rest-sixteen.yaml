# docs/experiments.md, ablation section: experiments 3 and 4 without
# resting (rest_s 0), seeds 1-50, against the default's rows of
# campaigns/sixteen.yaml (run that too, or pass its folder to
# `sil_campaign compare --with-a`).
#   ./sil_campaign run campaigns/no-rest-sixteen.yaml --out results/no-rest-sixteen
scenarios: [../scenarios/exp3.yaml, ../scenarios/exp4.yaml]
robots: [16]
seeds: 1-50
variants:
  - {name: no-rest, firmware: {rest_s: 0}}
