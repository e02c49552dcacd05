# docs/experiments.md, "What still fails": explorers that follow a wall
# after 120 s of looking for the object (seek_follow_after_s), and only
# in the swarm's first search (seek_follow_first), in experiments 3 and 4
# (seeds 1-50), against the default's rows of campaigns/sixteen.yaml
# (run that too, or pass its folder to `sil_campaign compare --with-a`).
#   ./sil_campaign run campaigns/seek-follow.yaml --out results/seek-follow
scenarios: [../scenarios/exp3.yaml, ../scenarios/exp4.yaml]
robots: [16]
seeds: 1-50
variants:
  - {name: sf120, firmware: {seek_follow_after_s: 120}}
  - {name: sf120-first, firmware: {seek_follow_after_s: 120, seek_follow_first: 1}}
