#!/usr/bin/env bash
# Renders the pictures under docs/images/ with noisefarm itself, from the jobs in examples/.
# Usage: docs/render_images.sh [path/to/noisefarm]   (default: build/release/bin/noisefarm)
set -euo pipefail
cd "$(dirname "$0")/.."
noisefarm=${1:-build/release/bin/noisefarm}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

render() {  # render NAME [JOB] [--set ...]: the first frame's PNG preview -> docs/images/NAME.png
  local name=$1
  shift
  "$noisefarm" --quiet render "$@" --frames 1 --set output.path="$work/$name.exr" \
    --set output.width=480 --set output.height=270 --set preview.png=true
  cp "$work/$name.png" "docs/images/$name.png"
}

render default
render white examples/white.toml --set pattern.frequency=60
render perlin-improved examples/perlin.toml --set pattern.frequency=6
