#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# `cmake --install` of the build tree into a fresh prefix, then a C++17 program outside the tree
# built against it twice, through find_package(noisefarm) and through pkg-config; its samples
# must be what the installed `noisefarm sample` prints. The Python package imports from the
# prefix with the prefix's Python. Usage: install_test.sh BUILD_DIR CXX CXXFLAGS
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
  share/man/man1/noisefarm.1.gz share/bash-completion/completions/noisefarm \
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
  [ "$version" = "$("$prefix/bin/noisefarm" --version | awk 'NR == 1 {print $2}')" ] || fail "$how: version $version"
  if [ "$devices" != 0 ]; then
    [ "$values " = "$expected" ] || fail "$how: samples '$values' differ from noisefarm sample's '$expected'"
  fi
}

cmake -S "$here/consumer" -B "$work/consumer" -G Ninja -DCMAKE_PREFIX_PATH="$prefix" \
  -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_CXX_FLAGS="$cxxflags" -DCMAKE_EXE_LINKER_FLAGS="$ldflags" \
  -DCMAKE_BUILD_RPATH="$libdir" > "$work/configure.log" 2>&1 || fail "find_package: $(cat "$work/configure.log")"
cmake --build "$work/consumer" > "$work/build.log" 2>&1 || fail "building against the package: $(cat "$work/build.log")"
check_consumer "find_package(noisefarm)" "$work/consumer/consumer"

# Every installed header on its own, as C++17 with pedantic warnings as errors: a plugin may
# include any one of them first.
for header in "$prefix"/include/noisefarm/*.h; do
  echo "#include <noisefarm/$(basename "$header")>" > "$work/header.cpp"
  # shellcheck disable=SC2086  # the flags are words
  "$cxx" -std=c++17 -Wall -Wextra -Wpedantic -Werror $cxxflags -fsyntax-only -I"$prefix/include" \
    "$work/header.cpp" 2> "$work/header.log" ||
    fail "noisefarm/$(basename "$header") is not C++17: $(head -n 20 "$work/header.log")"
done
echo "every header compiles as C++17"

export PKG_CONFIG_PATH=$libdir/pkgconfig
# shellcheck disable=SC2046,SC2086  # the flags are words
"$cxx" -std=c++17 $cxxflags "$here/consumer/main.cpp" -o "$work/consumer_pc" \
  $(pkg-config --cflags --libs noisefarm) -Wl,-rpath,"$libdir" $ldflags ||
  fail "building with pkg-config --cflags --libs noisefarm"
check_consumer "pkg-config" "$work/consumer_pc"

# The Python package, where the tree builds it: installed where the prefix's Python finds it,
# and imported with no PYTHONPATH, by the user site's Python (--prefix ~/.local) and by a
# virtual environment's (--prefix VENV).
if grep -q '^NOISEFARM_BUILD_PYTHON:BOOL=ON' "$build/CMakeCache.txt"; then
  python_check='import noisefarm; print(noisefarm.__file__, "%.9g" % noisefarm.sample("perlin", [[0.25, 0.5, 0.75]], seed=7)[0])'
  site=$(PYTHONUSERBASE=$prefix /usr/bin/python3 -c 'import site; print(site.getusersitepackages())')
  [ -e "$site/noisefarm/__init__.py" ] || fail "the package is not in the prefix's user site $site: $(cd "$prefix" && find . -path '*noisefarm/__init__.py')"
  output=$(cd / && PYTHONUSERBASE=$prefix /usr/bin/python3 -c "$python_check") || fail "import from the user site: $output"
  echo "user site: $output"
  [ "${output##* }" = "${expected%% *}" ] || fail "the package samples ${output##* }, noisefarm sample ${expected%% *}"
  /usr/bin/python3 -m venv --without-pip --system-site-packages "$work/venv"
  cmake --install "$build" --prefix "$work/venv" > "$work/venv.log" || fail "install into a venv: $(cat "$work/venv.log")"
  output=$(cd / && env -u PYTHONPATH "$work/venv/bin/python3" -c "$python_check") ||
    fail "import in the virtual environment: $output"
  echo "virtual environment: $output"
  [[ $output == "$work/venv/"* ]] || fail "the venv's Python imported another noisefarm: $output"
fi
echo "PASSED"
