#!/bin/bash
# compare-results.sh - do two sil_run builds give the same runs, bit for bit?
#
# Runs the same five short runs (exp1 seeds 1-3, exp2 seed 1 for 900 s, exp3
# seed 1 for 600 s) with both builds and compares every trajectory CSV and
# result.json (less wall time, real-time factor and keys only one side has).
# This is how a change that must not alter the simulation (a refactoring, an
# optimisation) is checked against the build before it.
set -u

usage() {
	cat <<'TXT'
Usage: scripts/compare-results.sh BEFORE_SIL_RUN AFTER_SIL_RUN [SCENARIO_DIR]

Runs exp1 (seeds 1, 2, 3), exp2 (seed 1, 900 s) and exp3 (seed 1, 600 s)
with both sil_run binaries and compares their trajectories and result.json
bit for bit (wall time and real-time factor excepted; keys that only one
side writes are ignored). SCENARIO_DIR defaults to scenarios/ of this
checkout. Exit status: 0 identical, 1 a difference (each one printed),
2 bad usage.
TXT
}

case "${1:-}" in -h | --help) usage; exit 0 ;; esac
[ $# -ge 2 ] && [ $# -le 3 ] || { usage >&2; exit 2; }
for b in "$1" "$2"; do
	[ -x "$b" ] || { echo "compare-results: $b is not an executable" >&2; exit 2; }
done
BEFORE=$1 AFTER=$2
sc=${3:-$(cd "$(dirname "$0")/.." && pwd)/scenarios}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

runs=("exp1_s1 exp1.yaml --seed 1" "exp1_s2 exp1.yaml --seed 2"
      "exp1_s3 exp1.yaml --seed 3" "exp2_s1 exp2.yaml --seed 1 --until 900"
      "exp3_s1 exp3.yaml --seed 1 --until 600")
fail=0
for r in "${runs[@]}"; do
	set -- $r
	name=$1 file=$2
	shift 2
	"$BEFORE" "$sc/$file" "$@" --quiet --out "$tmp/a/$name" >/dev/null 2>&1
	"$AFTER" "$sc/$file" "$@" --quiet --out "$tmp/b/$name" >/dev/null 2>&1
	/usr/bin/python3 - "$name" "$tmp/a/$name" "$tmp/b/$name" <<'PY' || fail=1
import filecmp, json, os, sys
name, a, b = sys.argv[1:]
bad = []
csvs = sorted(f for f in os.listdir(a) if f.endswith(".csv"))
if not csvs:
    bad.append("no trajectories written")
for f in csvs:
    if not os.path.exists(os.path.join(b, f)) or \
       not filecmp.cmp(os.path.join(a, f), os.path.join(b, f), shallow=False):
        bad.append(f)
def result(d):
    try:
        with open(os.path.join(d, "result.json")) as f:
            return json.load(f)
    except (OSError, ValueError) as e:
        bad.append("no whole result.json in %s (%s)" % (d, e))
        return {}
ra, rb = result(a), result(b)
skip = {"wall_time_s", "real_time_factor"}
def differ(x, y, path):
    # A key only one side has (a parameter added since) is not a difference.
    if isinstance(x, dict) and isinstance(y, dict):
        for k in x:
            if k in y and path + k not in skip:
                differ(x[k], y[k], path + k + ".")
    elif x != y:
        bad.append("result.json:" + path.rstrip("."))
differ(ra, rb, "")
for x in bad:
    print("compare-results: %s differs: %s" % (name, x))
sys.exit(1 if bad else 0)
PY
done
[ $fail = 0 ] && echo "compare-results: identical (${#runs[@]} runs)"
exit $fail
