#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Runs each libFuzzer target (built by `cmake --preset asan && cmake --build --preset asan`)
# for SECONDS (default 60): first over the inputs that once failed (tests/fuzz/regressions/),
# then fuzzing from the seeds. Any
# crash, leak, timeout or sanitizer report fails; the input that caused it is kept in
# build/asan/findings/ (copy it into tests/fuzz/regressions/ with the fix).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
bin=build/asan/bin
findings=build/asan/findings
mkdir -p "$findings"

run() {
  local target=$1 regressions=$2
  shift 2
  local corpus
  corpus=$(mktemp -d)
  echo "fuzz: $target: regressions, then $seconds s"
  if compgen -G "$regressions/*" > /dev/null; then
    "$bin/$target" -runs=0 "$regressions"/*
  fi
  "$bin/$target" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
    -artifact_prefix="$findings/$target-" "$corpus" "$@" 2>&1 | tail -n 25
  local status=${PIPESTATUS[0]}
  rm -rf "$corpus"
  return "$status"
}

# Jobs up to 32 KiB, so that mutations reach the parser's limits (33 levels, 4097 items).
run fuzz_job tests/fuzz/regressions/job examples tests/fuzz/job -dict=tests/fuzz/job.dict \
  -max_len=32768
run fuzz_points tests/fuzz/regressions/points tests/fuzz/points
run fuzz_cache tests/fuzz/regressions/cache tests/fuzz/cache -dict=tests/fuzz/cache.dict
