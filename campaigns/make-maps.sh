#!/bin/sh
# make-maps.sh [OUT]: the generated maps of docs/experiments.md, seeds
# 301-306 of each family (none of them was used for tuning: that was done
# on seeds 201-206), into OUT/ (default campaigns/maps/), for campaigns/generated.yaml.
set -eu
out=${1:-$(dirname "$0")/maps}
here=$(dirname "$0")
for family in corridor maze rooms open home-obstacles; do
	"$here/../sil_mapgen" "$family" --seeds 301-306 --out "$out"
done
