#!/bin/sh
# The old command line, now a thin call of sil_campaign (docs/campaigns.md):
# one scenario, robot counts and seeds become a campaign in OUT (resumable:
# the same command again skips the runs already done), then its summary
# (OUT/summary.md, OUT/figures/); prints OUT/runs.csv, one row per run.
#
#   scripts/run-experiments.sh [-j JOBS] [-o OUT] SCENARIO.yaml ROBOTS SEED...
#   scripts/run-experiments.sh -j 2 scenarios/exp2.yaml 8 1 2 3 4 5
#
# ROBOTS may be a comma-separated list (1,2,3,6,12). Needs make sil.
set -eu

jobs=
out=results
while getopts "j:o:h" opt; do
	case $opt in
	j) jobs=$OPTARG ;;
	o) out=$OPTARG ;;
	*) sed -n '2,10p' "$0"; exit 2 ;;
	esac
done
shift $((OPTIND - 1))
[ $# -ge 3 ] || { sed -n '2,10p' "$0" >&2; exit 2; }
scenario=$(readlink -f "$1")
robots=$2
shift 2
here=$(dirname "$0")
campaign=${SIL_CAMPAIGN:-$here/../tools/campaign/sil_campaign}
mkdir -p "$out"
seeds=$(echo "$@" | tr ' ' ',')
file="$out/$(basename "$scenario" .yaml)-campaign.yaml"
printf 'scenarios: [%s]\nrobots: [%s]\nseeds: [%s]\n' "$scenario" \
	"$robots" "$seeds" > "$file"
rc=0
"$campaign" run "$file" --out "$out/$(basename "$file" .yaml)" \
	${jobs:+-j "$jobs"} ${SIL_RUN:+--sil-run "$SIL_RUN"} >&2 || rc=$?
[ "$rc" -eq 130 ] && exit 130
"$campaign" summary "$out/$(basename "$file" .yaml)" >&2 || true
cat "$out/$(basename "$file" .yaml)/runs.csv"
exit "$rc"
