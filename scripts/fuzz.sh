#!/usr/bin/env bash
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

run fuzz_job tests/fuzz/regressions/job examples
run fuzz_points tests/fuzz/regressions/points tests/fuzz/points
