# docs/experiments.md, "What still fails": a check that saw no goal, with
# none seen for 60 s, goes half round the object before it pushes
# (blind_retrace_s), in experiments 3 and 4 (seeds 1-50), against the
# default's rows of campaigns/sixteen.yaml (run that too, or pass its
# folder to `sil_campaign compare --with-a`). The generated maps' rows:
# campaigns/generated.yaml with this variant added.
#   ./sil_campaign run campaigns/blind-retrace.yaml --out results/blind-retrace
#   ./sil_campaign pushes results/blind-retrace --until 1200
scenarios: [../scenarios/exp3.yaml, ../scenarios/exp4.yaml]
robots: [16]
seeds: 1-50
variants:
  - {name: br60, firmware: {blind_retrace_s: 60}}
