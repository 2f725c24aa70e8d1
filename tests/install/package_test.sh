#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# CPack's Debian packages of the build tree, split as Debian splits a library: each holds what
# it should, depends on the Debian packages its binaries link (dpkg-shlibdeps) and on this
# version of the library, carries its copyright file and changelog; the library has its shlibs
# file and ldconfig trigger; lintian finds no error or warning; and unpacked into a fresh root,
# the tool runs and the Python package imports. Usage: package_test.sh BUILD_DIR
set -euo pipefail
source "$(dirname "$0")/../support/script_test.sh"
build=$1
command -v dpkg-deb > /dev/null || skip "dpkg-deb is not installed (not a Debian system)"
command -v dpkg-shlibdeps > /dev/null || skip "dpkg-shlibdeps is not installed (apt-get install dpkg-dev)"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

cpack --config "$build/CPackConfig.cmake" -B "$work" > "$work/cpack.log" 2>&1 ||
  fail "cpack: $(cat "$work/cpack.log")"
version=$(sed -n 's/^CMAKE_PROJECT_VERSION:STATIC=//p' "$build/CMakeCache.txt")
library=libnoisefarm${version%.*}
python=$(grep -q '^NOISEFARM_BUILD_PYTHON:BOOL=ON' "$build/CMakeCache.txt" && echo python3-noisefarm || true)
declare -A deb
for package in noisefarm "$library" libnoisefarm-dev $python; do
  deb[$package]=$(find "$work" -maxdepth 1 -name "${package}_${version}_*.deb" | head -n 1)
  [ -n "${deb[$package]}" ] || fail "no package $package: $(ls "$work")"
  echo "package: $(basename "${deb[$package]}")"
done
[ "$(find "$work" -maxdepth 1 -name '*.deb' | wc -l)" = "${#deb[@]}" ] ||
  fail "packages beyond the four: $(ls "$work"/*.deb)"

field() { dpkg-deb -f "${deb[$1]}" "$2"; }
contents() { dpkg-deb -c "${deb[$1]}" | awk '{print $6}'; }
holds() {  # PACKAGE PATTERN WHAT
  grep -q "$2" <<< "$(contents "$1")" || fail "$1 lacks $3"
}
lacks() {
  ! grep -q "$2" <<< "$(contents "$1")" || fail "$1 holds $3, which belongs elsewhere"
}

# What each holds, and nothing of another's.
holds noisefarm '^./usr/bin/noisefarm$' "the tool"
holds noisefarm '^./usr/share/man/man1/noisefarm.1.gz$' "its compressed manual"
holds noisefarm '^./usr/share/bash-completion/completions/noisefarm$' "the bash completion"
lacks noisefarm 'libnoisefarm.so' "the library"
holds "$library" "/libnoisefarm.so.${version%.*}$" "the library under its SONAME"
lacks "$library" 'include/\|\.so$\|bin/' "the tool or the development files"
holds libnoisefarm-dev '^./usr/include/noisefarm/renderer.h$' "the headers"
holds libnoisefarm-dev '/libnoisefarm.so$' "the library's link"
holds libnoisefarm-dev '/cmake/noisefarm/noisefarmConfig.cmake$' "the CMake package"
holds libnoisefarm-dev '/pkgconfig/noisefarm.pc$' "the pkg-config file"
lacks libnoisefarm-dev 'libnoisefarm.so.' "the library itself"
if [ -n "$python" ]; then
  holds "$python" '^./usr/lib/python3/dist-packages/noisefarm/__init__.py$' "the package"
  holds "$python" '/noisefarm/_core.cpython-.*\.so$' "the compiled module"
  holds "$python" '/noisefarm/_core.pyi$' "the type stubs"
fi
for package in "${!deb[@]}"; do
  holds "$package" "^./usr/share/doc/$package/copyright$" "its copyright file"
  holds "$package" "^./usr/share/doc/$package/changelog.gz$" "its changelog"
  [ "$(field "$package" Version)" = "$version" ] || fail "$package's version"
done

# Dependencies: the linked Debian packages, this version of the library, PoCL recommended.
for package in ocl-icd-libopencl1 libopenexr libdeflate0 libfmt libpng16 libc6 libstdc++6; do
  grep -q "$package" <<< "$(field "$library" Depends)" || fail "$library's Depends lacks $package"
done
for package in noisefarm libnoisefarm-dev $python; do
  echo "$package Depends: $(field "$package" Depends)"
  grep -q "$library (= $version)" <<< "$(field "$package" Depends)" ||
    fail "$package does not depend on $library (= $version)"
done
grep -q pocl-opencl-icd <<< "$(field noisefarm Recommends)" || fail "PoCL is not recommended"
! grep -q pocl <<< "$(field noisefarm Depends)" || fail "PoCL must be recommended, not required"
if [ -n "$python" ]; then
  depends=$(field "$python" Depends)
  grep -q 'python3 (>= 3\.[0-9]*)' <<< "$depends" && grep -q 'python3 (<< 3\.[0-9]*)' <<< "$depends" &&
    grep -q python3-numpy <<< "$depends" || fail "$python's Depends lack its Python or NumPy: $depends"
fi
dpkg-deb -e "${deb[$library]}" "$work/control"
grep -qx "libnoisefarm ${version%.*} $library (= $version)" "$work/control/shlibs" ||
  fail "the shlibs file: $(cat "$work/control/shlibs" 2> /dev/null)"
grep -qx "activate-noawait ldconfig" "$work/control/triggers" || fail "no ldconfig trigger"

# lintian, as Debian's archive runs it: no error, no warning.
if command -v lintian > /dev/null; then
  lintian --fail-on error,warning --tag-display-limit 0 "${deb[@]}" > "$work/lintian.log" 2>&1 ||
    fail "lintian: $(cat "$work/lintian.log")"
  echo "lintian: $(wc -l < "$work/lintian.log") notes, no error or warning"
  cat "$work/lintian.log"
else
  [ -z "${CI:-}" ] || fail "lintian is not installed (scripts/setup.sh --ci installs it)"
  echo "lintian is not installed: the packages were not linted"
fi

# Unpacked together into a fresh root, the tool runs on the packaged library and the Python
# package imports from the package's files alone.
for package in "${!deb[@]}"; do dpkg-deb -x "${deb[$package]}" "$work/root"; done
library_dir=$(dirname "$(find "$work/root/usr/lib" -name 'libnoisefarm.so.*' | head -n 1)")
LD_LIBRARY_PATH=$library_dir "$work/root/usr/bin/noisefarm" devices > "$work/devices.txt" 2>&1 ||
  fail "noisefarm devices from the package: $(cat "$work/devices.txt")"
libraries=$(LD_LIBRARY_PATH=$library_dir ldd "$work/root/usr/bin/noisefarm")
grep -q "$work/root/usr/.*libnoisefarm" <<< "$libraries" ||
  fail "the packaged noisefarm does not load the packaged library: $libraries"
cat "$work/devices.txt"
if [ -n "$python" ]; then
  (cd / && LD_LIBRARY_PATH=$library_dir PYTHONPATH=$work/root/usr/lib/python3/dist-packages /usr/bin/python3 -c \
    'import noisefarm; print("python:", noisefarm.__file__, noisefarm.__version__, len(noisefarm.devices()), "devices")') ||
    fail "the packaged Python package does not import"
fi
echo "PASSED"
