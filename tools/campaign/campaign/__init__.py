"""sil_campaign: many sil_run runs as one campaign (docs/campaigns.md).

Modules: spec (the campaign file), runs (run folders and their state),
local (the local backend), slurm (the Slurm backend), progress, stats,
summary (CSV, Markdown) and figures (matplotlib), cli (the verbs).
"""
