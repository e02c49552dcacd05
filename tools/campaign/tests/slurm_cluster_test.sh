#!/bin/sh
# A real Slurm in the tests: start a private single-node cluster in a
# temporary folder (its own munge key and socket, slurm.conf, state and
# spool; slurmctld and slurmd on loopback, on free non-default ports),
# run a campaign of 6 short runs through `sil_campaign run --slurm`, and
# check that its summary equals the local backend's for the same campaign.
# Nothing system-wide is touched; every daemon started here is stopped by
# its process id whatever the outcome.
#
#   slurm_cluster_test.sh SIL_CAMPAIGN SIL_RUN SCENARIO.yaml
#
# Exit 0 passed, 77 skipped (not root: slurmd must be), else failed.
set -u
sil_campaign=$1
sil_run=$2
scenario=$3

if [ "$(id -u)" -ne 0 ]; then
	echo "SKIP: the private Slurm cluster needs root (slurmd runs jobs" \
	     "as their user); run make test as root to include it"
	exit 77
fi
for cmd in munged slurmctld slurmd sbatch squeue sinfo; do
	if ! command -v "$cmd" >/dev/null 2>&1 &&
	   [ ! -x "/usr/sbin/$cmd" ]; then
		echo "FAIL: $cmd is missing (make deps installs slurm-wlm and" \
		     "munge)"
		exit 1
	fi
done
PATH=$PATH:/usr/sbin
export PATH

tmp=$(mktemp -d /tmp/sil-slurm-test.XXXXXX) || exit 1
chmod 700 "$tmp"
pids=""

stop_daemons() {
	for pid in $pids; do
		kill "$pid" 2>/dev/null
	done
	for pid in $pids; do
		i=0
		while kill -0 "$pid" 2>/dev/null && [ $i -lt 50 ]; do
			sleep 0.2
			i=$((i + 1))
		done
		kill -9 "$pid" 2>/dev/null
	done
	pids=""
}

finish() {
	rc=$?
	stop_daemons
	if [ "$rc" -ne 0 ]; then
		for log in munged.log slurmctld.log slurmd.log; do
			[ -f "$tmp/$log" ] || continue
			echo "---- last lines of $log"
			tail -n 25 "$tmp/$log"
		done
	fi
	rm -rf "$tmp"
	exit "$rc"
}
trap finish EXIT
trap 'exit 130' INT TERM

fail() {
	echo "FAIL: $*"
	exit 1
}

# Two free loopback ports, neither Slurm's default 6817/6818.
ports=$(/usr/bin/python3 -c '
import socket
socks = []
for _ in range(2):
    s = socket.socket()
    s.bind(("127.0.0.1", 0))
    socks.append(s)
print(" ".join(str(s.getsockname()[1]) for s in socks))')
ctld_port=${ports% *}
slurmd_port=${ports#* }

# munge: own key, socket, pid, log and seed files.
dd if=/dev/urandom of="$tmp/munge.key" bs=1024 count=1 2>/dev/null
chmod 600 "$tmp/munge.key"
munged --foreground --force --socket="$tmp/munge.sock" \
	--key-file="$tmp/munge.key" --pid-file="$tmp/munged.pid" \
	--log-file="$tmp/munged.log" --seed-file="$tmp/munged.seed" \
	> "$tmp/munged.out" 2>&1 &
pids="$pids $!"
i=0
while [ ! -S "$tmp/munge.sock" ]; do
	i=$((i + 1))
	[ $i -lt 50 ] || fail "munged did not make its socket"
	sleep 0.2
done

mkdir -p "$tmp/state" "$tmp/spool"
cpus=$(nproc)
cat > "$tmp/slurm.conf" <<CONF
ClusterName=silcampaign
SlurmctldHost=localhost(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$tmp/munge.sock
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/slurmctld.log
SlurmdLogFile=$tmp/slurmd.log
PlugStackConfig=$tmp/plugstack.conf
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
MpiDefault=none
SwitchType=switch/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/backfill
JobCompType=jobcomp/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
ReturnToService=2
SlurmctldTimeout=30
SlurmdTimeout=30
InactiveLimit=0
MinJobAge=300
NodeName=silnode NodeHostname=localhost NodeAddr=127.0.0.1 CPUs=$cpus State=UNKNOWN
PartitionName=campaign Nodes=silnode Default=YES MaxTime=INFINITE State=UP
CONF
: > "$tmp/plugstack.conf"
SLURM_CONF=$tmp/slurm.conf
export SLURM_CONF

slurmctld -D -i -f "$tmp/slurm.conf" > "$tmp/slurmctld.out" 2>&1 &
pids="$pids $!"
slurmd -D -N silnode -f "$tmp/slurm.conf" > "$tmp/slurmd.out" 2>&1 &
pids="$pids $!"

i=0
until sinfo -h -N -o '%t' 2>/dev/null | grep -Eq '^(idle|mix|alloc)'; do
	i=$((i + 1))
	if [ $i -ge 150 ]; then
		sinfo -N 2>&1
		cat "$tmp/slurmctld.out" "$tmp/slurmd.out"
		fail "the node did not come up within 30 s"
	fi
	sleep 0.2
done
echo "private cluster up: slurmctld on 127.0.0.1:$ctld_port, slurmd on" \
     ":$slurmd_port, munge socket $tmp/munge.sock"

# The campaign: 1 scenario x 2 robot counts x 3 seeds, 8 simulated s.
cat > "$tmp/campaign.yaml" <<YAML
scenarios: [$scenario]
robots: [1, 2]
seeds: 1-3
until: 8
YAML

"$sil_campaign" run "$tmp/campaign.yaml" --out "$tmp/local" -j 2 \
	--sil-run "$sil_run" > "$tmp/local.out" 2>&1 ||
	{ cat "$tmp/local.out"; fail "the local campaign failed"; }

"$sil_campaign" run "$tmp/campaign.yaml" --out "$tmp/slurm" --slurm \
	--partition campaign --time 00:10:00 --runs-per-task 2 \
	--sil-run "$sil_run" > "$tmp/submit.out" 2>&1 ||
	{ cat "$tmp/submit.out"; fail "submitting failed"; }
cat "$tmp/submit.out"
job=$(tail -n 1 "$tmp/submit.out")
case $job in
''|*[!0-9]*) fail "no job id printed: $job" ;;
esac

# Bounded wait: the array leaves the queue, at most 5 minutes.
i=0
while squeue -h -j "$job" 2>/dev/null | grep -q .; do
	i=$((i + 1))
	[ $i -lt 300 ] || fail "job $job still queued after 300 s"
	sleep 1
done
"$sil_campaign" status "$tmp/slurm" > "$tmp/status.out" 2>&1 ||
	{ cat "$tmp/status.out"; fail "status reports failed runs"; }
cat "$tmp/status.out"
grep -q 'done *6' "$tmp/status.out" ||
	fail "not all 6 runs are done on Slurm"

# Resume submits only what is missing: nothing, then the one run removed.
"$sil_campaign" run "$tmp/campaign.yaml" --out "$tmp/slurm" --slurm \
	--sil-run "$sil_run" > "$tmp/again.out" 2>&1
grep -q "nothing to submit" "$tmp/again.out" ||
	{ cat "$tmp/again.out"; fail "a complete campaign was submitted again"; }
rm "$tmp/slurm/runs/$(basename "$scenario" .yaml)-r2-default-s2/result.json"
"$sil_campaign" run "$tmp/campaign.yaml" --out "$tmp/slurm" --slurm \
	--partition campaign --sil-run "$sil_run" > "$tmp/resume.out" 2>&1 ||
	{ cat "$tmp/resume.out"; fail "resubmitting failed"; }
grep -q "submitted job [0-9]*: 1 runs in 1 array tasks" "$tmp/resume.out" ||
	{ cat "$tmp/resume.out"; fail "resume did not submit exactly 1 run"; }
job=$(tail -n 1 "$tmp/resume.out")
i=0
while squeue -h -j "$job" 2>/dev/null | grep -q .; do
	i=$((i + 1))
	[ $i -lt 120 ] || fail "job $job still queued after 120 s"
	sleep 1
done

"$sil_campaign" summary "$tmp/local" --no-figures >/dev/null ||
	fail "summary of the local campaign failed"
"$sil_campaign" summary "$tmp/slurm" --no-figures >/dev/null ||
	fail "summary of the Slurm campaign failed"
cmp "$tmp/local/summary.csv" "$tmp/slurm/summary.csv" ||
	fail "summary.csv differs between the local and the Slurm backend"
cmp "$tmp/local/summary.md" "$tmp/slurm/summary.md" >/dev/null ||
	/usr/bin/python3 - "$tmp/local/summary.md" "$tmp/slurm/summary.md" <<'PY' ||
import sys
a, b = (open(p).read().splitlines() for p in sys.argv[1:])
# Only the "Campaign file" line may differ (none here: the same file).
sys.exit(0 if [l for l in a if not l.startswith("Campaign file")] ==
         [l for l in b if not l.startswith("Campaign file")] else 1)
PY
	fail "summary.md differs between the backends"
# runs.csv: the same bit for bit but for wall time and real-time factor.
/usr/bin/python3 - "$tmp/local/runs.csv" "$tmp/slurm/runs.csv" <<'PY' ||
import csv, sys
def rows(p):
    out = []
    for r in csv.DictReader(open(p)):
        for k in ("wall_time_s", "real_time_factor"):
            r.pop(k)
        out.append(r)
    return out
a, b = rows(sys.argv[1]), rows(sys.argv[2])
if len(a) != 6 or a != b:
    print("runs differ:", [x["run"] for x, y in zip(a, b) if x != y])
    sys.exit(1)
PY
	fail "runs.csv differs between the local and the Slurm backend"
echo "PASS: 6 runs through Slurm give the local backend's summary"
