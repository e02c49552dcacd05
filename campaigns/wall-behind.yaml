# docs/experiments.md, "What still fails" (pushing what does not move): a
# check without the goal whose 46-degree sonars see a wall right behind the
# object goes a quarter round it and pushes along the wall
# (wall_behind_m), in experiments 3 and 4 (seeds 1-50), against the
# default's rows of campaigns/sixteen.yaml.
#   ./sil_campaign run campaigns/wall-behind.yaml --out results/wall-behind
#   ./sil_campaign states results/wall-behind
scenarios: [../scenarios/exp3.yaml, ../scenarios/exp4.yaml]
robots: [16]
seeds: 1-50
variants:
  - {name: wb15, firmware: {wall_behind_m: 1.5}}
