#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# The device check: noisefarm on a machine with an NVIDIA GPU, beside PoCL's CPU device.
#
#   scripts/gpu-check.sh prepare   here, on Debian 12: the binaries and every library they and
#                                  PoCL need (Debian packages, unpacked), staged in .gpu-check/
#   scripts/gpu-check.sh run       there, on a bare x86-64 Linux with the vendor's driver: finds
#                                  its OpenCL library, registers it and the carried PoCL with the
#                                  carried ICD loader, runs the suite on the GPU, noisefarm bench
#                                  on every device, and renders the default job and a 1080p fBm
#                                  sequence on the GPU alone, the CPU alone and both
#
# Nothing is built or fetched on the device machine (it may reach no network): prepare builds
# here. run writes summary.md (the figures) and logs.tar.gz (every log and JSON) to --out.
# Through the device tool, one call:
#   scripts/gpu-check.sh prepare          # here
#   device run, carry [".gpu-check"], command: scripts/gpu-check.sh run --out "$OUT"
# tests/device/gpu_check_test.sh runs `run --skip-gpu --quick` in CI, from the build tree.
set -euo pipefail

repo=$(cd "$(dirname "$0")/.." && pwd)
stage=$repo/.gpu-check
build=$repo/build/test
out=${OUT:-$repo/gpu-check-results}
runtime=true
skip_gpu=false
quick=false
tests=""

usage() {
  sed -n '3,18p' "$0" | sed 's/^# \{0,1\}//'
  cat <<EOF

Options:
  prepare [--build DIR] [--stage DIR] [--no-runtime]
      --build       the CMake build whose binaries travel (default build/test; built if absent)
      --no-runtime  stage the binaries only: the machine has the libraries (as in CI)
  run [--stage DIR] [--out DIR] [--skip-gpu] [--quick] [--tests SPEC]
      --out         the results folder (default \$OUT, else gpu-check-results/)
      --skip-gpu    do not look for a vendor driver: PoCL's CPU device alone
      --quick       small frames and few of them: checks the steps, measures nothing
      --tests SPEC  the Catch2 test spec to run on the GPU (default: the whole suite)
EOF
}

fail() {
  echo "gpu-check: $*" >&2
  exit 1
}

# The loader's cache, also where /sbin is not on the PATH (a user's shell on Debian).
loader_cache() {
  "$(command -v ldconfig || echo /sbin/ldconfig)" -p 2>/dev/null
}

# --- prepare ---------------------------------------------------------------------------------

# The Debian packages that hold the libraries the given ELF files load, C and C++ runtimes left
# out: the machine's own are newer than Debian 12's and belong to its loader.
packages_of() {
  ldd "$@" 2>/dev/null | sed -n 's/.*=> \(\/[^ ]*\) .*/\1/p' | sort -u | while read -r lib; do
    dpkg -S "$(realpath "$lib")" 2>/dev/null || dpkg -S "$lib" 2>/dev/null ||
      dpkg -S "${lib#/usr}" 2>/dev/null || true
  done | cut -d: -f1 | sort -u | grep -vxE 'libc6|libgcc-s1|libstdc\+\+6' || true
}

# A stand-in for library SONAME (real file REAL) that defines every function DEPENDENT takes from
# it, with its symbol version, each one aborting: LLVM links Z3 for clang's static analyzer and
# libxml2 (with ICU, 15 MB) for Windows manifests, neither of which compiling OpenCL C calls,
# and the carry limit has no room for them.
stub_library() {
  local soname=$1 real=$2 dependent=$3 dir
  dir=$(mktemp -d)
  nm -D --defined-only "$real" | awk '{print $3}' | sed 's/@.*//' | sort -u >"$dir/defined"
  nm -D --undefined-only "$dependent" | awk '{print $2}' | sort -u |
    while IFS=@ read -r symbol version; do
      grep -qx "$symbol" "$dir/defined" && echo "$symbol ${version:-}"
    done >"$dir/symbols"
  awk '{printf "void %s(void) { stub_called(\"%s\"); }\n", $1, $1}' "$dir/symbols" |
    cat <(printf '#include <stdio.h>\n#include <stdlib.h>\nstatic void stub_called(const char* name) { fprintf(stderr, "%s: %%s is not carried\\n", name); abort(); }\n' "$soname") - \
      >"$dir/stub.c"
  awk 'NF == 2 {nodes[$2] = nodes[$2] " " $1 ";"} END {for (v in nodes) print v " { global:" nodes[v] " };"}' \
    "$dir/symbols" >"$dir/versions"
  local versioning=()
  [[ -s $dir/versions ]] && versioning=(-Wl,--version-script="$dir/versions")
  cc -shared -fPIC -O1 -o "$dir/$soname" -Wl,-soname,"$soname" "${versioning[@]}" "$dir/stub.c"
  echo "$dir/$soname"
}

prepare() {
  if [[ ! -x $build/bin/noisefarm_tests ]]; then
    [[ $build == "$repo/build/test" ]] || fail "$build has no bin/noisefarm_tests"
    (cd "$repo" && cmake --preset test && cmake --build --preset test)
  fi
  rm -rf "$stage"
  mkdir -p "$stage/bin" "$stage/lib"
  for program in noisefarm noisefarm_tests; do
    strip --strip-debug -o "$stage/bin/$program" "$build/bin/$program"
  done
  cp -P "$build"/lib/libnoisefarm.so* "$stage/lib/"
  strip --strip-debug "$stage"/lib/libnoisefarm.so.*.*.*
  git -C "$repo" rev-parse HEAD >"$stage/commit" 2>/dev/null || echo unknown >"$stage/commit"

  if $runtime; then
    local pocl
    pocl=$(realpath /usr/lib/x86_64-linux-gnu/libpocl.so.2) ||
      fail "PoCL is not installed here (scripts/setup.sh installs it)"
    local -a packages
    mapfile -t packages < <(
      {
        packages_of "$stage/bin/noisefarm" "$stage/lib/libnoisefarm.so" "$pocl" \
          /usr/lib/x86_64-linux-gnu/pocl/*.so
        printf '%s\n' libpocl2 libpocl2-common ocl-icd-libopencl1
      } | sort -u)
    local downloads root
    downloads=$(mktemp -d)
    root=$(mktemp -d)
    trap 'rm -rf "$downloads" "$root"' RETURN
    local stubbed=(libz3-4 libxml2 libicu72)
    mapfile -t packages < <(printf '%s\n' "${packages[@]}" | grep -vxF -f <(printf '%s\n' "${stubbed[@]}"))
    (cd "$downloads" && apt-get download "${packages[@]}" >/dev/null)
    for deb in "$downloads"/*.deb; do
      dpkg -x "$deb" "$root"
      dpkg-deb -f "$deb" Package Version | paste -sd= | tr -d ' ' | sed 's/Package:\(.*\)=Version:/\1=/'
    done >"$stage/packages.txt"
    rm -rf "$root/usr/share/doc" "$root/usr/share/man" "$root/usr/share/lintian" "$root/etc"
    local llvm=$root/usr/lib/x86_64-linux-gnu/libLLVM-15.so.1 soname stub
    for soname in libz3.so.4 libxml2.so.2; do
      stub=$(stub_library "$soname" "/usr/lib/x86_64-linux-gnu/$soname" "$llvm")
      mv "$stub" "$root/usr/lib/x86_64-linux-gnu/" && rm -r "$(dirname "$stub")"
      echo "$soname=stub" >>"$stage/packages.txt"
    done
    # PoCL's kernel library comes in one build per x86 feature level, 9 MB each; the carry
    # limit (64 MiB with the tree) holds three: the two any GPU server's processor has and the
    # generic one, which run links under the other names (slower built-ins, same results).
    find "$root/usr/share/pocl" -name 'kernel-x86_64-*.bc' \
      ! -name '*-GENERIC.bc' ! -name '*-avx2.bc' ! -name '*-avx512.bc' -delete
    tar -C "$root" -cf - . | xz -9 -T0 >"$stage/runtime.tar.xz"
  fi
  local tree_bytes stage_bytes
  tree_bytes=$(git -C "$repo" ls-files -z | (cd "$repo" && xargs -0 stat -c %s 2>/dev/null) |
    awk '{total += $1} END {print total + 0}')
  stage_bytes=$(du -sb "$stage" | cut -f1)
  local carried=0
  [[ -f $stage/packages.txt ]] && carried=$(wc -l <"$stage/packages.txt")
  echo "staged $(du -sh "$stage" | cut -f1) in $stage ($carried libraries); with the tree" \
    "$(((tree_bytes + stage_bytes) >> 20)) MiB of the device tool's 64"
  ((tree_bytes + stage_bytes < 64 << 20)) || fail "more than the device tool carries (64 MiB)"
}

# --- run -------------------------------------------------------------------------------------

# The vendor's OpenCL library: where the loader's cache, the distributions and NVIDIA's
# container toolkit put it.
find_nvidia_opencl() {
  local candidate
  for candidate in $(loader_cache | awk '/libnvidia-opencl\.so\.1/ {print $NF}') \
    /usr/lib/x86_64-linux-gnu/libnvidia-opencl.so.1 /usr/local/nvidia/lib64/libnvidia-opencl.so.1 \
    /usr/local/nvidia/lib/libnvidia-opencl.so.1 /usr/lib64/libnvidia-opencl.so.1 \
    /usr/lib/libnvidia-opencl.so.1; do
    [[ -e $candidate ]] && realpath "$candidate" && return 0
  done
  return 1
}

# Runs a step, its output in $results/NAME.log, and keeps going when it fails: the summary
# says which did.
step() {
  local name=$1
  shift
  local started=$SECONDS status=0
  echo "== $name: $*" >&2
  "$@" >"$results/$name.log" 2>&1 || status=$?
  echo "$name $status $((SECONDS - started))" >>"$results/steps.txt"
  ((status == 0)) || echo "   failed ($status), see $name.log" >&2
}

bench_device() {  # ID: noisefarm bench's JSON, alone in its file (warnings go to the log)
  "${carried[@]}" "$stage/bin/noisefarm" --device "$1" bench --json "${bench[@]}" \
    >"$results/bench-${1/:/.}.json"
}

render_job() {  # NAME DEVICES JOB-ARGS...: one timed render into its own folder, with --stats
  local name=$1 devices=$2
  shift 2
  mkdir -p "$work/renders/$name"
  (cd "$work/renders/$name" && "${carried[@]}" "$stage/bin/noisefarm" --devices "$devices" \
    render "$@" --stats "$results/$name.stats.json")
}

run() {
  [[ $(uname -m) == x86_64 ]] || fail "the staged binaries are x86-64; this is $(uname -m)"
  [[ -x $stage/bin/noisefarm ]] || fail "nothing staged in $stage: run \`$0 prepare\` first"
  local glibc
  glibc=$(getconf GNU_LIBC_VERSION | awk '{print $2}')
  [[ $(printf '%s\n' 2.36 "$glibc" | sort -V | sed -n 1p) == 2.36 ]] ||
    fail "the binaries were built against glibc 2.36 (Debian 12); this machine has $glibc"

  work=$(mktemp -d "${TMPDIR:-/tmp}/noisefarm-gpu-check.XXXXXX")
  results=$work/results
  mkdir -p "$results" "$out" "$work/vendors"
  local root=$work/root pocl libraries
  if [[ -f $stage/runtime.tar.xz ]]; then
    mkdir -p "$root"
    tar -C "$root" -xJf "$stage/runtime.tar.xz"
    for variant in avx avx_f16c avx_fma4 sse2 sse41 ssse3; do
      ln -sf kernel-x86_64-pc-linux-gnu-GENERIC.bc \
        "$root/usr/share/pocl/kernel-x86_64-pc-linux-gnu-$variant.bc"
    done
    pocl=$(ls "$root"/usr/lib/x86_64-linux-gnu/libpocl.so.2.*)
    libraries=$stage/lib:$root/usr/lib/x86_64-linux-gnu:$root/usr/lib/llvm-15/lib
  else
    pocl=$(loader_cache | awk '/libpocl\.so\.2 / {found = $NF} END {print found}')
    [[ -n $pocl ]] || fail "no runtime staged and no PoCL installed here"
    libraries=$stage/lib
  fi
  # Debian 12's libraries for noisefarm alone: the machine's own programs keep theirs.
  local carried=(env "LD_LIBRARY_PATH=$libraries${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}")
  # The loader reads this folder instead of /etc/OpenCL/vendors, so the devices are exactly
  # these two whatever else the machine has registered.
  echo "$pocl" >"$work/vendors/pocl.icd"
  local nvidia=""
  if ! $skip_gpu; then
    nvidia=$(find_nvidia_opencl) || fail "no libnvidia-opencl.so.1 found (--skip-gpu for PoCL alone)"
    echo "$nvidia" >"$work/vendors/nvidia.icd"
    # Registered system-wide too where it is not, for the user's own runs after this one.
    if [[ -w /etc && ! -e /etc/OpenCL/vendors/nvidia.icd ]]; then
      mkdir -p /etc/OpenCL/vendors && echo "$nvidia" >/etc/OpenCL/vendors/nvidia.icd
    fi
  fi
  export OCL_ICD_VENDORS=$work/vendors POCL_CACHE_DIR=$work/pocl-cache
  export NOISEFARM_CACHE_DIR=$work/noisefarm-cache
  export NOISEFARM_TEST_SOURCE_DIR=$repo NOISEFARM_TEST_EXECUTABLE=$stage/bin/noisefarm
  unset OCL_ICD_FILENAMES

  {
    echo "commit $(cat "$stage/commit" 2>/dev/null || echo unknown), $(date -u +%FT%TZ)"
    echo "kernel $(uname -r), glibc $glibc, $(nproc) CPUs: $(sed -n 's/^model name\s*: //p;T;q' /proc/cpuinfo)"
    command -v nvidia-smi >/dev/null && nvidia-smi --query-gpu=name,driver_version,memory.total \
      --format=csv,noheader
    echo "NVIDIA OpenCL: ${nvidia:-skipped}; PoCL: $pocl"
  } >"$results/machine.txt" 2>&1
  "${carried[@]}" "$stage/bin/noisefarm" devices | tee "$results/devices.txt"
  "${carried[@]}" "$stage/bin/noisefarm" devices --json >"$results/devices.json"
  local gpu cpu  # the first device of each type, "" where there is none
  read -r gpu cpu < <(python3 -c 'import json, sys
devices = json.load(sys.stdin)
print(*(next((d["id"] for d in devices if d["type"] == t), "-") for t in ("gpu", "cpu")))' \
    <"$results/devices.json")
  [[ $gpu == - ]] && gpu=""
  [[ $cpu == - ]] && cpu=""
  [[ -n $cpu ]] || fail "PoCL's CPU device did not load (devices.txt)"
  $skip_gpu || [[ -n $gpu ]] || fail "the NVIDIA driver loaded no GPU device (devices.txt)"

  local test_device=${gpu:-$cpu} size=(--set output.width=1920 --set output.height=1080)
  local frames=(--frames 1-48) bench=()
  if $quick; then
    size=(--set output.width=64 --set output.height=36)
    frames=(--frames 1-4)
    bench=(--width 64 --height 36 --frames 1)
  fi
  local spec=("~[cross-device]")  # its own step below, with every device
  [[ -n $tests ]] && spec=("$tests")
  # Bounded, so that one hung test leaves the rest of the check its time.
  step tests timeout -k 10 240 "${carried[@]}" "$stage/bin/noisefarm_tests" --device "$test_device" -r compact \
    "${spec[@]}"
  step cross-device timeout -k 10 90 "${carried[@]}" "$stage/bin/noisefarm_tests" "[cross-device]" -r compact
  for id in $gpu $cpu; do
    step "bench-${id/:/.}" bench_device "$id"
  done
  local kinds=(cpu all)
  [[ -n $gpu ]] && kinds=(gpu cpu all)
  for kind in "${kinds[@]}"; do
    step "fire-$kind" render_job "fire-$kind" "$kind" "${size[@]}" "${frames[@]}" --preview none
    step "fbm-$kind" render_job "fbm-$kind" "$kind" "$repo/examples/fbm.toml" "${size[@]}" \
      "${frames[@]}" --preview none
  done
  python3 "$repo/scripts/gpu_check_summary.py" "$results" >"$out/summary.md"
  tar -C "$results" -czf "$out/logs.tar.gz" .
  rm -rf "$work"
  cat "$out/summary.md"
}

command=${1:-}
[[ $command == prepare || $command == run ]] || {
  usage
  [[ $command == -h || $command == --help ]] && exit 0
  exit 2
}
shift
while (($#)); do
  case $1 in
    --build) build=$(realpath "$2") && shift ;;
    --stage) stage=$(realpath -m "$2") && shift ;;
    --out) out=$(realpath -m "$2") && shift ;;
    --tests) tests=$2 && shift ;;
    --no-runtime) runtime=false ;;
    --skip-gpu) skip_gpu=true ;;
    --quick) quick=true ;;
    -h | --help) usage && exit 0 ;;
    *) usage >&2 && exit 2 ;;
  esac
  shift
done
"$command"
