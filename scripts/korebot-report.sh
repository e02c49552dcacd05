#!/bin/sh
# korebot-report.sh BUILD_DIR - report on the robot binary BUILD_DIR's
# khepera_fw and check that it can go onto a KoreBot II.
#
# Prints its path, `file` output and size, then checks with readelf that
#  - it NEEDs none of the simulator's libraries (LCM, ODE, OSMesa/GL,
#    libyaml, GLib, libpng),
#  - it is 32-bit ARM, EABI, soft-float, for no newer core than the
#    XScale's ARMv5TE.
# Exit status 0 if every check passes, 1 if one fails, 2 on bad usage.
# Used by `make korebot` (the Makefile's korebot-report target).
set -eu

if [ $# -ne 1 ]; then
	echo "usage: $0 BUILD_DIR" >&2
	exit 2
fi
bin="$1/app/korebot/khepera_fw"
if [ ! -f "$bin" ]; then
	echo "korebot-report: $bin is not built" >&2
	exit 1
fi

# The cross binutils if present, else the host's (they read ARM ELF too).
pick() {
	for t in "$@"; do
		if command -v "$t" >/dev/null 2>&1; then
			echo "$t"
			return 0
		fi
	done
	return 1
}
readelf=$(pick arm-linux-gnueabi-readelf arm-angstrom-linux-gnueabi-readelf readelf) || {
	echo "korebot-report: no readelf" >&2
	exit 1
}
size=$(pick arm-linux-gnueabi-size arm-angstrom-linux-gnueabi-size size || true)

failed=0
fail() {
	echo "korebot-report: FAIL: $*"
	failed=1
}

echo "khepera_fw: $bin"
if command -v file >/dev/null 2>&1; then
	file -b "$bin" | sed 's/^/  file: /'
fi
echo "  bytes on disk: $(wc -c <"$bin")"
if [ -n "$size" ]; then
	"$size" "$bin" | sed 's/^/  /'
fi

header=$("$readelf" -h "$bin")
attrs=$("$readelf" -A "$bin" 2>/dev/null || true)
# a static binary has no dynamic section, hence no NEEDED entries
needed=$("$readelf" -d "$bin" 2>/dev/null | sed -n 's/.*(NEEDED).*\[\(.*\)\]/\1/p')

echo "  NEEDED: $(echo $needed)"
for lib in $needed; do
	case "$lib" in
	liblcm*|libode*|libOSMesa*|libosmesa*|libGL*|libyaml*|libglib-*|\
	libgobject-*|libgio-*|libgthread-*|libgmodule-*|libpng*)
		fail "links a simulator library: $lib" ;;
	esac
done

echo "$header" | grep -q 'Class:.*ELF32' || fail "not a 32-bit ELF"
echo "$header" | grep -q 'Machine:.*ARM' || fail "not an ARM binary"
flags=$(echo "$header" | sed -n 's/^ *Flags: *//p')
echo "  ELF flags: $flags"
case "$flags" in
*EABI*) ;;
*) fail "not EABI (flags: $flags)" ;;
esac
case "$flags" in
*hard-float*) fail "hard-float ABI: the XScale has no FPU" ;;
esac
if echo "$attrs" | grep -q 'Tag_ABI_VFP_args'; then
	fail "passes floats in VFP registers (hard-float)"
fi
if echo "$attrs" | grep -Eq 'Tag_FP_arch:|Tag_Advanced_SIMD_arch:'; then
	fail "uses floating-point or SIMD hardware the XScale lacks"
fi
arch=$(echo "$attrs" | sed -n 's/^ *Tag_CPU_arch: *//p')
echo "  CPU architecture: ${arch:-not recorded}"
case "$arch" in
""|v4|v4T|v5T|v5TE|v5TEJ) ;;
*) fail "needs $arch, newer than the XScale's ARMv5TE" ;;
esac

# The C library's minimum kernel: the KoreBot II's Angstrom runs 2.6.24.
abi=$("$readelf" -n "$bin" 2>/dev/null | sed -n 's/.*OS: Linux, ABI: *//p')
if [ -n "$abi" ]; then
	echo "  minimum kernel (C library ABI tag): $abi"
	case "$abi" in
	2.4.*|2.6.[0-9]|2.6.1[0-9]|2.6.2[0-4]) ;;
	*) echo "  note: newer than the robot's 2.6.24: build the copy for the" \
		"robot with K-Team's toolchain (docs/korebot.md)" ;;
	esac
fi

if [ "$failed" -ne 0 ]; then
	exit 1
fi
echo "korebot-report: OK: ARM EABI soft-float, no simulator libraries"
