# Benchmarks (Google Benchmark): kernel throughput per registered noise, EXR encoding cost, and
# the default job end to end.
# Figures and how to reproduce them: docs/performance.md.
find_package(benchmark REQUIRED)

foreach(name bench_noise bench_exr bench_sequence)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE noisefarm::runtime noisefarm_warnings benchmark::benchmark
                        fmt::fmt)
endforeach()
