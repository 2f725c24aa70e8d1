#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# scripts/gpu-check.sh without a GPU: it stages this build (the libraries are the machine's), runs
# every CPU step on PoCL, and writes the summary and the logs; it refuses what it cannot do.
# Usage: gpu_check_test.sh BUILD_DIR
set -uo pipefail
source "$(dirname "$0")/../support/script_test.sh"
script=$(dirname "$0")/../../scripts/gpu-check.sh
build=$1
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT

bash "$script" run --stage "$dir/stage" --out "$dir/out" --skip-gpu 2>"$dir/err" &&
  fail "run with nothing staged succeeded"
grep -q "nothing staged" "$dir/err" || fail "run with nothing staged: $(cat "$dir/err")"
bash "$script" run --sideways >/dev/null 2>&1
(($? == 2)) || fail "an unknown option does not exit 2"

bash "$script" prepare --no-runtime --build "$build" --stage "$dir/stage" ||
  fail "prepare --no-runtime failed"
[[ -x $dir/stage/bin/noisefarm && -x $dir/stage/bin/noisefarm_tests ]] || fail "binaries not staged"
bash "$script" run --stage "$dir/stage" --out "$dir/out" --skip-gpu --quick --tests "[cross-device]" \
  >"$dir/log" 2>&1 || fail "run --skip-gpu failed: $(tail -20 "$dir/log")"

summary=$dir/out/summary.md
for step in tests cross-device bench-0.0 fire-cpu fbm-cpu fire-all fbm-all; do
  grep -q "^| $step | 0 |" "$summary" || fail "step $step did not pass: $(cat "$summary")"
done
grep -q "^| fbm-8 perlin 3D | [0-9]" "$summary" || fail "no bench figures in the summary"
grep -q "^| fire-all | 4 |" "$summary" || fail "no render figures in the summary"
tar -tzf "$dir/out/logs.tar.gz" >"$dir/listing" || fail "logs.tar.gz unreadable"
for file in devices.json machine.txt bench-0.0.json fire-all.stats.json tests.log; do
  grep -q "^\./$file$" "$dir/listing" || fail "$file missing from logs.tar.gz"
done
echo "gpu-check's CPU steps pass"
