# SPDX-License-Identifier: Apache-2.0
# Benchmarks (Google Benchmark): kernel throughput per registered noise, EXR encoding cost, the
# default job end to end, and start-up to the first kernel.
# Figures and how to reproduce them: docs/performance.md.
find_package(benchmark REQUIRED)
# libnoise (Debian's libnoise-dev ships no CMake or pkg-config files), the peer bench_noise
# compares against.
find_path(LIBNOISE_INCLUDE_DIR libnoise/noise.h REQUIRED)
find_library(LIBNOISE_LIBRARY noise REQUIRED)

foreach(name bench_noise bench_exr bench_sequence)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE noisefarm::runtime noisefarm_warnings benchmark::benchmark
                        fmt::fmt)
endforeach()
target_include_directories(bench_noise SYSTEM PRIVATE ${LIBNOISE_INCLUDE_DIR})
target_link_libraries(bench_noise PRIVATE ${LIBNOISE_LIBRARY} Threads::Threads)
target_link_libraries(bench_sequence PRIVATE OpenEXR::OpenEXR)  # its global thread count

# Start-up runs the CLI itself, a process per launch.
add_executable(bench_startup bench_startup.cpp)
target_link_libraries(bench_startup PRIVATE noisefarm_warnings benchmark::benchmark fmt::fmt)
target_compile_definitions(bench_startup PRIVATE NOISEFARM_EXECUTABLE="$<TARGET_FILE:noisefarm>")
add_dependencies(bench_startup noisefarm)
