# docs/experiments.md, maps nobody tuned for, with the thesis's own
# controller (the thesis preset): the 30 generated maps of
# campaigns/generated.yaml (campaigns/make-maps.sh first), 8 and 16
# robots, seeds 1-5.
#   campaigns/make-maps.sh && ./sil_campaign run campaigns/thesis-generated.yaml --out results/thesis-generated
scenarios:
  - maps/corridor-s301.yaml
  - maps/corridor-s302.yaml
  - maps/corridor-s303.yaml
  - maps/corridor-s304.yaml
  - maps/corridor-s305.yaml
  - maps/corridor-s306.yaml
  - maps/maze-s301.yaml
  - maps/maze-s302.yaml
  - maps/maze-s303.yaml
  - maps/maze-s304.yaml
  - maps/maze-s305.yaml
  - maps/maze-s306.yaml
  - maps/rooms-s301.yaml
  - maps/rooms-s302.yaml
  - maps/rooms-s303.yaml
  - maps/rooms-s304.yaml
  - maps/rooms-s305.yaml
  - maps/rooms-s306.yaml
  - maps/open-s301.yaml
  - maps/open-s302.yaml
  - maps/open-s303.yaml
  - maps/open-s304.yaml
  - maps/open-s305.yaml
  - maps/open-s306.yaml
  - maps/home-obstacles-s301.yaml
  - maps/home-obstacles-s302.yaml
  - maps/home-obstacles-s303.yaml
  - maps/home-obstacles-s304.yaml
  - maps/home-obstacles-s305.yaml
  - maps/home-obstacles-s306.yaml
robots: [8, 16]
seeds: 1-5
variants:
  - {name: thesis, preset: thesis}
