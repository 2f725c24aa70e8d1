# SPDX-License-Identifier: Apache-2.0
# libFuzzer targets (clang: the `asan` preset, beside the sanitized suite). .ci/run runs each for a bounded time, seeded
# from examples/ and job/ (jobs), points/ and cache/, with the dictionaries here; inputs that
# once crashed stay in regressions/ and run first.
foreach(target IN ITEMS fuzz_cache fuzz_job fuzz_points)
  add_executable(${target} ${target}.cpp)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(${target} PRIVATE noisefarm::runtime)
endforeach()
target_sources(fuzz_points PRIVATE ${PROJECT_SOURCE_DIR}/cli/commands/point_reader.cpp)
target_include_directories(fuzz_points PRIVATE ${PROJECT_SOURCE_DIR}/cli)
target_link_libraries(fuzz_points PRIVATE fmt::fmt)
target_include_directories(fuzz_cache PRIVATE ${PROJECT_SOURCE_DIR}/runtime)
target_link_libraries(fuzz_cache PRIVATE fmt::fmt)
