#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# CPack's .deb of the build tree: its dependencies name Debian's packages (from dpkg-shlibdeps),
# an OpenCL driver is recommended, and installed into a fresh root it runs `noisefarm devices`.
# Usage: package_test.sh BUILD_DIR
set -euo pipefail
source "$(dirname "$0")/../support/script_test.sh"
build=$1
command -v dpkg-deb > /dev/null || skip "dpkg-deb is not installed (not a Debian system)"
command -v dpkg-shlibdeps > /dev/null || skip "dpkg-shlibdeps is not installed (apt-get install dpkg-dev)"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

cpack --config "$build/CPackConfig.cmake" -B "$work" > "$work/cpack.log" 2>&1 ||
  fail "cpack: $(cat "$work/cpack.log")"
deb=$(find "$work" -maxdepth 1 -name 'noisefarm_*.deb' | head -n 1)
[ -n "$deb" ] || fail "no .deb: $(cat "$work/cpack.log")"
echo "package: $(basename "$deb")"
depends=$(dpkg-deb -f "$deb" Depends)
recommends=$(dpkg-deb -f "$deb" Recommends)
echo "Depends: $depends"
echo "Recommends: $recommends"
for package in ocl-icd-libopencl1 libopenexr libdeflate0 libfmt libpng16 libc6 libstdc++6; do
  grep -q "$package" <<< "$depends" || fail "Depends lacks $package"
done
grep -q pocl-opencl-icd <<< "$recommends" || fail "PoCL is not recommended"
! grep -q pocl <<< "$depends" || fail "PoCL must be recommended, not required"

contents=$(dpkg-deb -c "$deb")
grep -q './usr/lib/.*libnoisefarm.so' <<< "$contents" || fail "the package lacks libnoisefarm"
grep -q './usr/lib/.*cmake/noisefarm/noisefarmConfig.cmake' <<< "$contents" ||
  fail "the package lacks the CMake package"
grep -q './usr/include/noisefarm/renderer.h' <<< "$contents" || fail "the package lacks the headers"
grep -q './usr/share/man/man1/noisefarm.1' <<< "$contents" || fail "the package lacks the man page"
grep -q './usr/share/bash-completion/completions/noisefarm' <<< "$contents" ||
  fail "the package lacks the bash completion"
grep -q './usr/share/doc/noisefarm/LICENSE' <<< "$contents" || fail "the package lacks its licence"
grep -q './usr/share/doc/noisefarm/copyright' <<< "$contents" ||
  fail "the package lacks its Debian copyright file"
dpkg-deb -x "$deb" "$work/root"
"$work/root/usr/bin/noisefarm" devices > "$work/devices.txt" 2>&1 ||
  fail "noisefarm devices from the package: $(cat "$work/devices.txt")"
libraries=$(ldd "$work/root/usr/bin/noisefarm")
grep -q "$work/root/usr/.*libnoisefarm" <<< "$libraries" ||
  fail "the packaged noisefarm does not load the packaged library"
cat "$work/devices.txt"
# The Python module, where the tree built it: importable from the package's files alone.
module=$(find "$work/root/usr/lib" -name 'noisefarm.cpython-*.so' | head -n 1)
if [ -n "$module" ]; then
  PYTHONPATH=$(dirname "$module") /usr/bin/python3 -c \
    'import noisefarm; print("python:", noisefarm.__version__, len(noisefarm.devices()), "devices")' ||
    fail "the packaged Python module does not import"
fi
echo "PASSED"
