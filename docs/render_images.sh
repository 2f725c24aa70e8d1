#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Renders the pictures under docs/images/ with noisefarm itself.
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
    --set output.width=320 --set output.height=180 --set preview.png=true
  cp "$work/$name.png" "docs/images/$name.png"
}

render white examples/white.toml --set pattern.frequency=40
for noise in value perlin perlin-classic perlin-improved perlin-wavelet value-gradient \
             lattice-convolution simplex worley sparse-convolution; do
  render "$noise" --set pattern.type="\"$noise\"" --set pattern.frequency=6 --set pattern.seed=3
done
# Worley's outputs.
for output in f2-f1 cell-id edge smooth-f1; do
  render "worley-$output" --set 'pattern.type="worley"' --set pattern.frequency=8 \
    --set pattern.seed=3 --set pattern.output="\"$output\""
done
# Spot noise: gaussian spots, and ellipses following a flow.
render spot --set 'pattern.type="spot"' --set pattern.dimensions=2 --set pattern.frequency=12 \
  --set pattern.seed=3 --set pattern.density=3
render spot-flow --set 'pattern.type="spot"' --set pattern.dimensions=2 \
  --set pattern.frequency=12 --set pattern.seed=3 --set 'pattern.spot="ellipse"' \
  --set pattern.size=0.9 --set pattern.aspect=0.15 --set pattern.flow=1 --set pattern.density=6
render white-gaussian examples/white.toml --set pattern.frequency=40 \
  --set 'pattern.distribution="gaussian"' --set pattern.normalize=true

# The interpolation schemes of value noise, side by side (2D, as in the lecture).
for interp in linear cosine hermite quintic catmull-rom composed wiener; do
  render "value-$interp" --set 'pattern.type="value"' --set pattern.dimensions=2 \
    --set pattern.frequency=8 --set pattern.seed=3 --set pattern.interp="\"$interp\""
done
# Value -> value-gradient -> gradient noise on one lattice, as the lecture compares them.
for weight in 0.0 0.25 0.5 0.75 1.0; do
  render "value-gradient-$weight" --set 'pattern.type="value-gradient"' \
    --set pattern.dimensions=2 --set pattern.frequency=8 --set pattern.seed=3 \
    --set pattern.weight="$weight"
done

# Whole-image noises: pixel-lattice noises, so no frequency.
for alpha in 0.5 1 2; do
  render "colored-$alpha" --set 'pattern.type="colored"' --set pattern.seed=3 \
    --set pattern.alpha="$alpha"
done
for beta in 2 3 4; do
  render "spectral-$beta" --set 'pattern.type="spectral"' --set pattern.seed=3 \
    --set pattern.beta="$beta"
done
render convolution-box --set 'pattern.type="convolution"' --set pattern.seed=3
render convolution-box-4 --set 'pattern.type="convolution"' --set pattern.seed=3 \
  --set pattern.iterations=4
render convolution-lecture --set 'pattern.type="convolution"' --set pattern.seed=3 \
  --set 'pattern.filter="lecture"' --set pattern.iterations=2
render convolution-gaussian --set 'pattern.type="convolution"' --set pattern.seed=3 \
  --set 'pattern.filter="gaussian"' --set pattern.sigma=3
render integral-1d --set 'pattern.type="integral"' --set pattern.seed=3 --set pattern.dimensions=1
render integral --set 'pattern.type="integral"' --set pattern.seed=3
render integral-2 --set 'pattern.type="integral"' --set pattern.seed=3 --set pattern.order=2
for hurst in 0.3 0.8; do
  render "midpoint-$hurst" --set 'pattern.type="midpoint"' --set pattern.seed=3 \
    --set pattern.hurst="$hurst"
done
render midpoint-1d --set 'pattern.type="midpoint"' --set pattern.seed=3 --set pattern.dimensions=1 \
  --set pattern.hurst=0.5

# Patterns (docs/patterns.md): the example jobs, and every built-in ramp on one fBm.
for example in fbm turbulence ridged billow; do
  render "pattern-$example" "examples/$example.toml"
done
for octaves in 1 3 '"auto"'; do
  render "fbm-octaves-$(echo "$octaves" | tr -d '"')" --set 'pattern.type="fbm"' \
    --set pattern.seed=3 --set pattern.frequency=3 --set pattern.octaves="$octaves" \
    --set pattern.velocity=[0,0,0]
done
for ramp in grey fire clouds sky marble wood terrain; do
  render "ramp-$ramp" --set 'pattern.type="fbm"' --set pattern.seed=3 --set pattern.frequency=3 \
    --set pattern.octaves=6 --set pattern.normalize=true --set pattern.ramp="\"$ramp\"" \
    --set pattern.velocity=[0,0,0]
done
# The gradient examples/warp-image.toml warps: the identity function, as an input image,
# encoded as sRGB (as input PNGs are decoded) so that it reads back as the identity.
"$noisefarm" --quiet render --frames 1 --set pattern.type=identity --set output.width=256 \
  --set output.height=144 --set output.path="$work/gradient.exr" --set preview.transfer=srgb
cp "$work/gradient.png" examples/images/gradient.png
for example in modulate-wood-rings modulate-wood-grain modulate-marble-bands modulate-marble-veins \
               warp-swirl warp-image; do
  render "pattern-$example" "examples/$example.toml"
done
render pattern-blend --set 'pattern.type="blend"' --set pattern.weight=0.45 --set pattern.seed=3 \
  --set pattern.frequency=3 --set 'pattern.a.type="marble"' --set 'pattern.b.type="worley"' \
  --set 'pattern.b.output="f1"' --set 'pattern.ramp="marble"'
for example in marble-light marble-strong wood clouds; do
  render "pattern-$example" "examples/$example.toml"
done
# Whole-image noises as children: turbulence over coloured noise, and the lecture's averaged
# turbulence warping the gradient.
render pattern-turbulence-colored --set 'pattern.type="turbulence"' --set pattern.dimensions=2 \
  --set pattern.seed=3 --set pattern.octaves=5 --set pattern.normalize=true \
  --set 'pattern.noise.type="colored"' --set pattern.noise.alpha=1.5 --set pattern.noise.field_width=80
render pattern-warp-averaged examples/averaged-turbulence.toml

# Animations: an example's whole sequence as the GIF preview noisefarm writes, and its first
# frame as a still.
animate() {  # animate NAME JOB WIDTH HEIGHT
  "$noisefarm" --quiet render "$2" --preview png,gif --set output.path="$work/$1/$1.####.exr" \
    --set output.width="$3" --set output.height="$4"
  cp "$work/$1/$1.gif" "docs/images/$1.gif"
  cp "$(ls "$work/$1/"*.png | head -1)" "docs/images/$1.png"
}
# The disc examples/fire-mask.toml burns: the rings function thresholded, as an input image.
"$noisefarm" --quiet render --frames 1 --set pattern.type=rings --set pattern.frequency=1.4 \
  --set output.width=128 --set output.height=128 --set 'pattern.ramp="custom"' \
  --set 'pattern.ramp_stops=[[0,0,0,0],[0.5,0,0,0],[0.5,1,1,1],[1,1,1,1]]' \
  --set output.path="$work/disc.exr"
cp "$work/disc.png" examples/images/disc-mask.png
animate fire examples/fire.toml 320 180
animate fire-mask examples/fire-mask.toml 320 180
animate fire-point examples/fire-point.toml 180 320
animate clouds examples/clouds.toml 320 180
animate fbm-loop examples/fbm-loop.toml 320 180

# The lecture's 1D example: identity perturbed by 1D turbulence at two strengths, plotted.
"$noisefarm" --quiet render examples/turbulence-1d.toml --csv \
  --set output.path="$work/turbulence-1d.exr"
"$noisefarm" --quiet render examples/turbulence-1d-strong.toml --csv \
  --set output.path="$work/turbulence-1d-strong.exr"
"$noisefarm" plot "$work/turbulence-1d.csv" "$work/turbulence-1d-strong.csv" \
  -o docs/images/turbulence-1d.png --width 640 \
  --height 320
