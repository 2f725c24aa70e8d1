#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Storage faults on a real file system: a 4 MiB tmpfs (mounted here, as root) fills up mid-
# sequence, and a read-only one refuses the job. Disk full must exit 3 naming the path and the
# cause, leave no temporary or truncated file under a final name, keep the frames written
# before it valid, and `--resume` must complete the sequence once there is room. Exits 77
# (CTest: skipped), saying why, where it cannot mount.
#
# Usage: storage_test.sh NOISEFARM_EXECUTABLE
set -euo pipefail

noisefarm=$(realpath "$1")
source "$(dirname "$0")/../support/script_test.sh"

[ "$(id -u)" -eq 0 ] || skip "mounting a tmpfs needs root, and this is uid $(id -u)"
command -v idiff > /dev/null || skip "idiff is not installed (scripts/setup.sh installs it)"
tmp=$(mktemp -d /tmp/noisefarm-storage.XXXXXX)
mkdir "$tmp/small" "$tmp/reference"
cleanup() {
  mountpoint -q "$tmp/small" && umount "$tmp/small"
  rm -rf "$tmp"
}
trap cleanup EXIT
mount -t tmpfs -o size=4m tmpfs "$tmp/small" 2> "$tmp/mount.err" ||
  skip "cannot mount a tmpfs: $(cat "$tmp/mount.err")"

# ~0.9 MiB a frame (RGBA float, no compression): the 4 MiB fill up at the fifth frame.
args=(render --frames 1-12 --preview none --set pattern.type=perlin-improved
  --set output.width=240 --set output.height=240 --set output.pixel=float
  --set output.compression=none --set output.path=frames/n.####.exr)

(cd "$tmp/reference" && "$noisefarm" --quiet "${args[@]}")

# 1. Disk full.
cd "$tmp/small"
set +e
"$noisefarm" "${args[@]}" > out.log 2> err.log
code=$?
set -e
[ "$code" -eq 3 ] || fail "disk full: exit code $code, expected 3 ($(cat err.log))"
grep -q "^ERROR: .*frames/n\.[0-9]*\.exr.*No space left on device" err.log ||
  fail "disk full: the error names no path and cause: $(cat err.log)"
leftovers=$(find . -name '*nftmp*')
[ -z "$leftovers" ] || fail "disk full: temporary files left behind: $leftovers"
written=$(find frames -name 'n.*.exr' | sort)
[ -n "$written" ] || fail "disk full: no frame was written before the disk filled up"
[ "$(wc -l <<< "$written")" -lt 12 ] || fail "disk full: every frame fitted; the test proves nothing"
for frame in $written; do
  idiff -fail 0 -failpercent 0 -warn 0 "$frame" "$tmp/reference/$frame" > idiff.log 2>&1 ||
    fail "disk full: $frame, written before the fault, is not whole: $(cat idiff.log)"
done
echo "disk full: exit 3, $(wc -l <<< "$written") whole frames kept: $(head -1 err.log)"

# 2. Room again: --resume renders only what is missing, and the sequence is complete.
rm -f out.log err.log idiff.log
mount -o remount,size=64m "$tmp/small"
"$noisefarm" "${args[@]}" --resume > out.log 2> err.log ||
  fail "resume after freeing space failed: $(cat err.log)"
grep -q "already written" out.log || fail "resume did not skip the frames written: $(cat out.log)"
for frame in $(seq -f %04g 1 12); do
  idiff -fail 0 -failpercent 0 -warn 0 "frames/n.$frame.exr" "$tmp/reference/frames/n.$frame.exr" \
    > idiff.log 2>&1 || fail "after resume, frame $frame differs: $(cat idiff.log)"
done
echo "resumed: 12 frames equal an uninterrupted render"

# 3. A read-only file system: refused before any device work, nothing created.
cd "$tmp"
umount "$tmp/small"
mount -t tmpfs -o size=1m,ro tmpfs "$tmp/small"
set +e
(cd "$tmp/small" && "$noisefarm" "${args[@]}") > "$tmp/ro.log" 2>&1
code=$?
set -e
[ "$code" -eq 2 ] || fail "read-only: exit code $code, expected 2 ($(cat "$tmp/ro.log"))"
grep -q "output.path: the folder .* is not writable (Read-only file system)" "$tmp/ro.log" ||
  fail "read-only: unclear error: $(cat "$tmp/ro.log")"
echo "read-only: exit 2: $(head -1 "$tmp/ro.log")"
echo "PASSED"
