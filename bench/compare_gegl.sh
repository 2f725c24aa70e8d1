#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# A sequence of 1920x1080 frames of 8-octave simplex fBm written as EXR, two ways: GEGL (what an
# image-processing user reaches for) scripted one process per frame, as such a user would, and
# one `noisefarm render` with its defaults (RGBA half, ZIP; seed 0, Gustavson's simplex table),
# then at seed 1 (simplex's hashed gradients), then with GEGL's output format (one float channel,
# ZIP). Prints each one's seconds and noisefarm's speed-up.
# Usage: bench/compare_gegl.sh [path/to/noisefarm] [frames]   (default build/release/bin/noisefarm,
# 240 frames; needs Debian's gegl). Figures: docs/performance.md, "Against GEGL".
set -euo pipefail
cd "$(dirname "$0")/.."
noisefarm=${1:-build/release/bin/noisefarm}
frames=${2:-240}
if ! command -v gegl >/dev/null; then
  echo "gegl is not installed (Debian: apt-get install gegl)" >&2
  exit 77
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

seconds_of() {  # seconds_of COMMAND...: runs it, prints its wall time in seconds
  local start end
  start=$(date +%s.%N)
  "$@"
  end=$(date +%s.%N)
  awk -v a="$start" -v b="$end" 'BEGIN { print b - a }'
}

gegl_frames() {  # a different seed a frame: GEGL's simplex noise has no time axis
  for ((i = 1; i <= frames; ++i)); do
    gegl -o "$work/gegl.$(printf %04d "$i").exr" -- gegl:simplex-noise scale=0.004 iterations=8 \
      seed="$i" gegl:crop width=1920 height=1080
  done
}

noisefarm_frames() {  # noisefarm_frames NAME [--set ...]
  local name=$1
  shift
  "$noisefarm" --quiet render --frames "1-$frames" --preview none \
    --set output.path="$work/$name.####.exr" --set output.width=1920 --set output.height=1080 \
    --set pattern.type=fbm --set pattern.octaves=8 --set pattern.noise.type=simplex \
    --set pattern.dimensions=3 "$@"
}

for seed in 0 1; do  # PoCL compiles each kernel once; its cache serves the runs below
  "$noisefarm" --quiet render --frames 1 --output none --preview none \
    --set pattern.type=fbm --set pattern.octaves=8 --set pattern.noise.type=simplex \
    --set pattern.dimensions=3 --set pattern.noise.seed=$seed
done
gegl_seconds=$(seconds_of gegl_frames)
default_seconds=$(seconds_of noisefarm_frames default)
hashed_seconds=$(seconds_of noisefarm_frames hashed --set pattern.noise.seed=1)
y_seconds=$(seconds_of noisefarm_frames y --set output.channels=y --set output.pixel=float)
printf '%d frames 1920x1080, 8-octave simplex fBm, EXR\n' "$frames"
printf '  gegl, a process a frame (Y float ZIP)  %8.1f s\n' "$gegl_seconds"
ratio() { awk -v a="$1" -v b="$2" 'BEGIN { print a / b }'; }
printf '  noisefarm, defaults (RGBA half ZIP)    %8.1f s   %5.1fx faster\n' "$default_seconds" \
  "$(ratio "$gegl_seconds" "$default_seconds")"
printf '  noisefarm, seed 1 (hashed simplex)     %8.1f s   %5.1fx faster\n' "$hashed_seconds" \
  "$(ratio "$gegl_seconds" "$hashed_seconds")"
printf '  noisefarm, Y float ZIP                 %8.1f s   %5.1fx faster\n' "$y_seconds" \
  "$(ratio "$gegl_seconds" "$y_seconds")"
