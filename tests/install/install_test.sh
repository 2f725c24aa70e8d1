#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# `cmake --install` of the build tree into a fresh prefix, then a program outside the tree built
# against it twice, through find_package(noisefarm) and through pkg-config; its samples must be
# what the installed `noisefarm sample` prints. Usage: install_test.sh BUILD_DIR CXX CXXFLAGS
# LDFLAGS (the tree's compiler and flags: a sanitized library needs a sanitized program).
set -euo pipefail
source "$(dirname "$0")/../support/script_test.sh"
build=$1 cxx=$2 cxxflags=$3 ldflags=$4
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
prefix=$work/prefix

cmake --install "$build" --prefix "$prefix" > "$work/install.log" || fail "cmake --install: $(cat "$work/install.log")"
for file in bin/noisefarm include/noisefarm/renderer.h include/noisefarm/version.h \
  share/man/man1/noisefarm.1 share/bash-completion/completions/noisefarm \
  share/doc/noisefarm/LICENSE; do
  [ -e "$prefix/$file" ] || fail "$file is not installed"
done
libdir=$(dirname "$(find "$prefix" -name 'libnoisefarm.so' | head -n 1)")
[ -n "$libdir" ] && [ -e "$libdir/pkgconfig/noisefarm.pc" ] && [ -e "$libdir/cmake/noisefarm/noisefarmConfig.cmake" ] ||
  fail "libnoisefarm.so, its pkg-config file or its CMake package is missing: $(cd "$prefix" && find . -type f)"

# The installed tool runs from the prefix alone (its rpath), not from the build tree.
# (ldd's output whole first: grep -q would close the pipe under it, and pipefail fail the test.)
libraries=$(ldd "$prefix/bin/noisefarm")
grep -q "$prefix/.*libnoisefarm" <<< "$libraries" ||
  fail "the installed noisefarm does not load the installed library: $libraries"
expected="$(echo '0.25,0.5,0.75
1.5,2.5,3.5' | "$prefix/bin/noisefarm" sample --noise perlin --seed 7 | tr '\n' ' ')"

check_consumer() {
  local how=$1 program=$2
  local output
  output=$("$program") || fail "$how: the program failed: $output"
  echo "$how: $output"
  read -r version devices values <<< "$output"
  [ "$version" = "$("$prefix/bin/noisefarm" --version | awk '{print $NF}')" ] || fail "$how: version $version"
  if [ "$devices" != 0 ]; then
    [ "$values " = "$expected" ] || fail "$how: samples '$values' differ from noisefarm sample's '$expected'"
  fi
}

cmake -S "$here/consumer" -B "$work/consumer" -G Ninja -DCMAKE_PREFIX_PATH="$prefix" \
  -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_CXX_FLAGS="$cxxflags" -DCMAKE_EXE_LINKER_FLAGS="$ldflags" \
  -DCMAKE_BUILD_RPATH="$libdir" > "$work/configure.log" 2>&1 || fail "find_package: $(cat "$work/configure.log")"
cmake --build "$work/consumer" > "$work/build.log" 2>&1 || fail "building against the package: $(cat "$work/build.log")"
check_consumer "find_package(noisefarm)" "$work/consumer/consumer"

export PKG_CONFIG_PATH=$libdir/pkgconfig
# shellcheck disable=SC2046,SC2086  # the flags are words
"$cxx" -std=c++20 $cxxflags "$here/consumer/main.cpp" -o "$work/consumer_pc" \
  $(pkg-config --cflags --libs noisefarm) -Wl,-rpath,"$libdir" $ldflags ||
  fail "building with pkg-config --cflags --libs noisefarm"
check_consumer "pkg-config" "$work/consumer_pc"
echo "PASSED"
