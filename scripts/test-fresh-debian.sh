#!/bin/bash
# Run the CI entry point (.ci/run) on a freshly bootstrapped Debian 12 root,
# so that a package missing from scripts/install-deps.sh shows up: the CI
# machine keeps whatever earlier sessions installed and cannot see it.
# See --help. Needs root (mmdebstrap, chroot, mount).
set -euo pipefail

usage() {
	cat <<'EOF'
Usage: scripts/test-fresh-debian.sh [--keep] [--dir DIR] [--mirror URL]
                                    [--commit REV] [--help]

Bootstraps a fresh Debian 12 (bookworm) root with mmdebstrap (--variant=apt,
plus git and make), clones the repository's committed REV (default HEAD; the
work tree's uncommitted changes are not used) into /src there, and runs
`bash .ci/run` inside it (chroot, CI=true), which installs the dependencies
with scripts/install-deps.sh and runs `make test`.

  --keep        keep the root afterwards (for debugging; it says where).
                Enter it with: chroot DIR /bin/bash (mount /proc first).
  --dir DIR     build the root in DIR (must not exist; default: a new
                folder under ${TMPDIR:-/var/tmp}).
  --mirror URL  Debian mirror (default: the first bookworm mirror in
                /etc/apt/sources.list*, else http://deb.debian.org/debian).
  --commit REV  the commit to test (default HEAD).
  --help        this text.

Needs root and the mmdebstrap package (apt-get install mmdebstrap). Takes
many minutes: the whole build and test suite runs three times (host,
sanitizers, robot under QEMU). The last line says PASS or FAIL.
Exit status: 0 pass, 1 .ci/run failed, 2 bad usage, 3 the root could not be
set up.
EOF
}

keep=0
root=""
mirror=""
rev=HEAD
while [ $# -gt 0 ]; do
	case "$1" in
	--help|-h) usage; exit 0 ;;
	--keep) keep=1 ;;
	--dir|--mirror|--commit)
		if [ $# -lt 2 ]; then
			echo "test-fresh-debian: $1 needs a value" >&2; exit 2
		fi
		case "$1" in
		--dir) root="$2" ;;
		--mirror) mirror="$2" ;;
		--commit) rev="$2" ;;
		esac
		shift ;;
	*) echo "test-fresh-debian: unknown option '$1' (see --help)" >&2
	   exit 2 ;;
	esac
	shift
done

fail_setup() {
	echo "test-fresh-debian: $*" >&2
	echo "test-fresh-debian: FAIL (setup)"
	exit 3
}

[ "$(id -u)" -eq 0 ] || fail_setup "needs root (mmdebstrap, chroot, mount)"
command -v mmdebstrap >/dev/null 2>&1 ||
	fail_setup "needs mmdebstrap: apt-get install --no-install-recommends mmdebstrap"

repo="$(cd "$(dirname "$0")/.." && pwd)"
sha="$(git -C "$repo" rev-parse --verify -q "$rev^{commit}")" ||
	fail_setup "no such commit: $rev"

# The Debian mirrors this machine is configured for: one-line entries
# ("deb URL SUITE ...") and deb822 ones ("URIs:" with "Suites:").
configured_mirror() {	# $1 = suite
	local f
	for f in /etc/apt/sources.list /etc/apt/sources.list.d/*.list; do
		[ -r "$f" ] || continue
		awk -v s="$1" '$1 == "deb" {
			i = 2; if ($2 ~ /^\[/) while ($i !~ /\]$/) i++
			if ($2 ~ /^\[/) i++
			if ($(i + 1) == s) { print $i; exit }
		}' "$f"
	done
	for f in /etc/apt/sources.list.d/*.sources; do
		[ -r "$f" ] || continue
		awk -v s="$1" 'BEGIN { RS = ""; FS = "\n" } {
			uri = ""; ok = 0
			for (i = 1; i <= NF; i++) {
				if ($i ~ /^URIs:/) { split($i, a, " "); uri = a[2] }
				if ($i ~ /^Suites:/) {
					n = split($i, b, " ")
					for (j = 2; j <= n; j++) if (b[j] == s) ok = 1
				}
			}
			if (ok && uri != "") { print uri; exit }
		}' "$f"
	done
}

if [ -z "$mirror" ]; then
	mirror="$(configured_mirror bookworm | head -n 1)"
	[ -n "$mirror" ] || mirror="http://deb.debian.org/debian"
fi
security="$(configured_mirror bookworm-security | head -n 1)"
sources=("deb $mirror bookworm main" "deb $mirror bookworm-updates main")
[ -n "$security" ] && sources+=("deb $security bookworm-security main")

if [ -z "$root" ]; then
	root="$(mktemp -d "${TMPDIR:-/var/tmp}/fresh-debian.XXXXXX")"
	rmdir "$root"	# mmdebstrap wants to make it
elif [ -e "$root" ]; then
	fail_setup "$root exists; give a new folder"
fi

mounted=()
cleanup() {
	local i status=$?
	trap - EXIT INT TERM HUP
	for ((i = ${#mounted[@]} - 1; i >= 0; i--)); do
		umount -R "${mounted[i]}" 2>/dev/null ||
			umount -l "${mounted[i]}" 2>/dev/null ||
			echo "test-fresh-debian: cannot unmount ${mounted[i]}" >&2
	done
	if [ "$keep" -eq 1 ]; then
		echo "test-fresh-debian: root kept in $root"
	elif [ -d "$root" ]; then
		# Never remove through a mount that is still there (/dev!).
		if findmnt -rn -o TARGET | grep -q "^$root\(/\|$\)"; then
			echo "test-fresh-debian: $root still has mounts;" \
			     "not removed" >&2
		else
			rm -rf --one-file-system "$root"
		fi
	fi
	exit "$status"
}
trap cleanup EXIT
trap 'exit 130' INT
trap 'exit 143' TERM
trap 'exit 129' HUP

echo "test-fresh-debian: commit $sha"
echo "test-fresh-debian: mirror $mirror${security:+, security $security}"
echo "test-fresh-debian: bootstrapping bookworm into $root"
mmdebstrap --variant=apt --include=git,make bookworm "$root" \
	"${sources[@]}" || fail_setup "mmdebstrap failed"

# A clean clone of the committed tree, not the work tree.
git clone -q --no-checkout "$repo" "$root/src" ||
	fail_setup "git clone failed"
if ! git -C "$root/src" cat-file -e "$sha^{commit}" 2>/dev/null; then
	git -C "$root/src" fetch -q "$repo" "$sha" ||
		fail_setup "commit $sha is not reachable from $repo"
fi
git -C "$root/src" -c advice.detachedHead=false checkout -q "$sha" ||
	fail_setup "git checkout $sha failed"

cp -L /etc/resolv.conf "$root/etc/resolv.conf" 2>/dev/null || true
for m in proc sys dev; do
	mkdir -p "$root/$m"
	case "$m" in
	proc) mount -t proc proc "$root/proc" ;;
	sys) mount -t sysfs sysfs "$root/sys" ;;
	dev) mount --bind /dev "$root/dev" ;;
	esac || fail_setup "cannot mount /$m in $root"
	mounted+=("$root/$m")
done
# A real machine has its cgroups mounted (systemd does it); slurmd, which
# the campaign tool's Slurm test starts, refuses to run without them.
# rslave: unmounting our copy must never reach the host's mounts.
if mountpoint -q /sys/fs/cgroup; then
	mount --rbind /sys/fs/cgroup "$root/sys/fs/cgroup" ||
		fail_setup "cannot mount /sys/fs/cgroup in $root"
	mounted+=("$root/sys/fs/cgroup")
	mount --make-rslave "$root/sys/fs/cgroup" ||
		fail_setup "cannot make $root/sys/fs/cgroup a slave mount"
fi

echo "test-fresh-debian: running .ci/run in the fresh root"
status=0
chroot "$root" /usr/bin/env -i CI=true HOME=/root LANG=C.UTF-8 TERM=dumb \
	PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin \
	/bin/bash -c 'cd /src && bash .ci/run' || status=$?

if [ "$status" -eq 0 ]; then
	echo "test-fresh-debian: PASS ($sha)"
	exit 0
fi
echo "test-fresh-debian: FAIL (.ci/run exit $status, $sha)"
exit 1
