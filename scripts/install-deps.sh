#!/bin/sh
# Install the Debian packages the build needs, only those missing.
# Used by `make deps`; safe to run again. Exit status non-zero if apt fails.
set -eu

packages="cmake make gcc pkg-config libode-dev libyaml-dev liblcm-dev liblcm-bin
libglib2.0-dev libcmocka-dev libosmesa6-dev libpng-dev libcairo2-dev libgif-dev
fonts-dejavu-core
gcc-arm-linux-gnueabi libc6-dev-armel-cross qemu-user-static clang-format-14 cppcheck
python3 python3-yaml python3-numpy python3-matplotlib slurm-wlm munge chromium"

missing=""
for p in $packages; do
	if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
		missing="$missing $p"
	fi
done

[ -z "$missing" ] && exit 0

echo "make deps: installing$missing"
if [ "$(id -u)" -eq 0 ]; then
	sudo=""
elif command -v sudo >/dev/null 2>&1; then
	sudo="sudo"
else
	echo "make deps: need root or sudo to install:$missing" >&2
	exit 1
fi
$sudo apt-get update -q
# shellcheck disable=SC2086
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q --no-install-recommends $missing
