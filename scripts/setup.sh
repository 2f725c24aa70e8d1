#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Installs the Debian 12 packages noisefarm needs to build, test and render; installs only what is missing.
# With --ci, also what CI runs beyond the build: Slurm and munge for the test that runs a
# single-node Slurm cluster, clang and its libFuzzer runtime for the fuzz targets, clang-tidy,
# cppcheck, bash-completion for the completion test with it loaded, and lintian for the test of
# the Debian packages. A workstation need not (on a systemd machine the Slurm and munge packages
# start daemons).
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config ccache
  pocl-opencl-icd ocl-icd-opencl-dev opencl-c-headers opencl-clhpp-headers clinfo
  libopenexr-dev libdeflate-dev openexr openimageio-tools ffmpeg
  catch2 libbenchmark-dev libnoise-dev
  libcli11-dev libtoml11-dev nlohmann-json3-dev libfmt-dev libpng-dev libvkfft-dev
  libcairo2-dev fonts-dejavu-core libopencolorio-dev
  python3-dev pybind11-dev python3-numpy python3-pytest python3-openimageio
)
if [ "${1:-}" = "--ci" ]; then
  packages+=(slurm-wlm slurm-client munge clang libclang-rt-14-dev clang-tidy cppcheck
    bash-completion lintian)
fi

missing=()
for package in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" ||
    missing+=("$package")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages present"
  exit 0
fi

echo "setup: installing ${missing[*]}"
sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
