#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# noisefarm against FastNoise2, the fastest CPU noise library, side by side in interleaved rounds:
# each round runs FastNoise2's harness (../shared/bench/fn2_grid.cpp, built by hand with clang
# outside the repository: docs/performance.md, "Against FastNoise2") and `noisefarm bench` on
# the CPU device, at 1 and then 2 threads, over the same 1920x1080 slice of 3D noise (noisefarm
# bench's frequency 16 across the width: a feature of 120 px, fn2_grid --scale 120) at hashed
# seeds. The machine's second vCPU comes and goes in phases of seconds, so one round proves
# nothing: the table gives each side's median over the rounds and the median ratio with the
# lowest and highest round's.
# Usage: bench/compare_fastnoise2.sh FN2_GRID [path/to/noisefarm] [rounds] [device]
#        (default build/release/bin/noisefarm, 5 rounds, device 0:0: PoCL; threads through
#        POCL_MAX_PTHREAD_COUNT)
set -euo pipefail
cd "$(dirname "$0")/.."
if [[ $# -lt 1 || ! -x $1 ]]; then
  echo "usage: $0 FN2_GRID [path/to/noisefarm] [rounds] [device]" >&2
  echo "  FN2_GRID: ../shared/bench/fn2_grid.cpp built against FastNoise2 (clang)" >&2
  exit 2
fi
fn2=$1
noisefarm=${2:-build/release/bin/noisefarm}
rounds=${3:-5}
device=${4:-0:0}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

for ((round = 1; round <= rounds; ++round)); do
  for threads in 1 2; do
    echo "round $round/$rounds, $threads thread(s)" >&2
    "$fn2" --threads "$threads" --frames 50 --scale 120 --seed 1 \
      perlin simplex value cellular fbm8 >"$work/fn2.$round.$threads.txt"
    POCL_MAX_PTHREAD_COUNT=$threads "$noisefarm" --quiet --device "$device" bench --json \
      --frames 20 >"$work/nf.$round.$threads.json"
  done
done

python3 - "$work" "$rounds" <<'EOF'
import json, re, statistics, sys
work, rounds = sys.argv[1], int(sys.argv[2])
# noisefarm bench's names against fn2_grid's.
pairs = [("perlin 3D", "perlin"), ("simplex 3D", "simplex"), ("value 3D", "value"),
         ("worley f1 3D", "cellular"), ("fbm-8 perlin 3D", "fbm8")]
print("| noise | threads | noisefarm Msamples/s | FastNoise2 Msamples/s | ratio (lowest-highest round) |")
print("|---|---|---|---|---|")
for nf_name, fn2_name in pairs:
    for threads in (1, 2):
        nf, fn2 = [], []
        for r in range(1, rounds + 1):
            with open(f"{work}/nf.{r}.{threads}.json") as f:
                patterns = json.load(f)["devices"][0]["patterns"]
            nf.append(next(p["msamples_per_second"] for p in patterns if p["name"] == nf_name))
            with open(f"{work}/fn2.{r}.{threads}.txt") as f:
                line = next(l for l in f if f"noise={fn2_name} " in l)
            fn2.append(float(re.search(r"msps=([0-9.]+)", line).group(1)))
        ratios = [a / b for a, b in zip(nf, fn2)]
        print(f"| {nf_name} | {threads} | {statistics.median(nf):.0f} | {statistics.median(fn2):.0f}"
              f" | {statistics.median(ratios):.2f} ({min(ratios):.2f}-{max(ratios):.2f}) |")
EOF
