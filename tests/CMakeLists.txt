# SPDX-License-Identifier: Apache-2.0
# The test suite: Catch2 v2 test cases, each one a CTest test, kernels run on an OpenCL device
# (PoCL's CPU device in CI).
find_package(Catch2 REQUIRED)
include(Catch)

set(NOISEFARM_GOLDEN_DIR ${CMAKE_CURRENT_SOURCE_DIR}/golden CACHE PATH "Golden reference CSVs")

add_executable(noisefarm_tests
  main.cpp
  analysis_test.cpp
  isotropy_test.cpp
  cli_test.cpp
  cross_device_test.cpp
  device_form_test.cpp
  color_test.cpp
  exr_test.cpp
  farm_test.cpp
  hostile_test.cpp
  job_test.cpp
  ramp_test.cpp
  registry_test.cpp
  render_test.cpp
  sequence_test.cpp
  schedule/scheduler_test.cpp
  fractal/fractal_test.cpp
  image/convolution_test.cpp
  pattern/blend_test.cpp
  pattern/composition_test.cpp
  pattern/field_test.cpp
  pattern/fire_test.cpp
  pattern/image_source_test.cpp
  image/fourier_noise_test.cpp
  image/image_noise_test.cpp
  image/integral_test.cpp
  image/midpoint_test.cpp
  noise/lattice_convolution_test.cpp
  noise/perlin_classic_test.cpp
  noise/perlin_test.cpp
  noise/perlin_improved_test.cpp
  noise/simplex_test.cpp
  noise/sparse_convolution_test.cpp
  noise/spot_test.cpp
  noise/value_gradient_test.cpp
  noise/value_test.cpp
  noise/worley_test.cpp
  noise/white_test.cpp
  support/cli_runner.cpp
  support/golden.cpp
  support/png_reader.cpp
  support/spectrum.cpp
  support/test_device.cpp)
target_include_directories(noisefarm_tests PRIVATE .)
target_compile_definitions(noisefarm_tests PRIVATE
  NOISEFARM_EXECUTABLE="$<TARGET_FILE:noisefarm>"
  NOISEFARM_GOLDEN_DIR="${NOISEFARM_GOLDEN_DIR}"
  NOISEFARM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(noisefarm_tests PRIVATE noisefarm::runtime noisefarm_warnings Catch2::Catch2 fmt::fmt
                      OpenEXR::OpenEXR PNG::PNG nlohmann_json::nlohmann_json)
add_dependencies(noisefarm_tests noisefarm)
# [sweep] marks the sweeps of the whole registry (every noise, dimension and parameter through
# its kernels): their work is OpenCL, which the sanitizers cannot see, so the sanitized run
# leaves them out (label `sweep`, CMakePresets.json) and spends its time on the host's code.
# The sweeps are the longest tests: listed first, they start first.
catch_discover_tests(noisefarm_tests TEST_SPEC "[sweep]" TEST_LIST noisefarm_sweep_tests
                     PROPERTIES LABELS sweep)
catch_discover_tests(noisefarm_tests TEST_SPEC "~[sweep]~[cross-device]")

# Frames agree across devices: here PoCL's pthread and basic devices, two schedulers' shares of
# one render (scripts/gpu-check.sh runs the same test beside a GPU's vendor driver).
add_test(NAME "frames agree across devices, alone and together, within the stated tolerance"
         COMMAND noisefarm_tests "[cross-device]")
set_tests_properties("frames agree across devices, alone and together, within the stated tolerance"
                     PROPERTIES ENVIRONMENT "POCL_DEVICES=pthread basic" LABELS cross-device)

# A real single-node Slurm cluster renders a job's chunks (skipped, saying why, where Slurm
# cannot run: scripts/setup.sh --ci installs it).
add_test(NAME "a single-node Slurm cluster renders a job in array tasks like one local render"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/farm/slurm_cluster_test.sh $<TARGET_FILE:noisefarm>)
set_tests_properties("a single-node Slurm cluster renders a job in array tasks like one local render"
                     PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600 LABELS farm)

# The rendering tests again with every device in a discrete GPU's form (NOISEFARM_DEVICE_FORM=gpu:
# a pixel a work-item, frames read back from device memory), as a GPU renders them, on PoCL
# (the scheduler's tests, timed, stay in the device's own form).
add_test(NAME "the rendering tests pass in a discrete GPU's form (NOISEFARM_DEVICE_FORM=gpu)"
         COMMAND noisefarm_tests "[render],[pattern],[fractal],[fire]")
set_tests_properties("the rendering tests pass in a discrete GPU's form (NOISEFARM_DEVICE_FORM=gpu)"
                     PROPERTIES ENVIRONMENT NOISEFARM_DEVICE_FORM=gpu LABELS gpu-form)

# The device check's CPU steps, its GPU steps skipped (scripts/gpu-check.sh, docs/performance.md).
add_test(NAME "scripts/gpu-check.sh stages this build and runs its CPU steps, GPU steps skipped"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/device/gpu_check_test.sh ${PROJECT_BINARY_DIR})
set_tests_properties("scripts/gpu-check.sh stages this build and runs its CPU steps, GPU steps skipped"
                     PROPERTIES TIMEOUT 300 LABELS device)

# A disk that fills up mid-sequence and a read-only one, on tmpfs mounts (skipped, saying why,
# where the test cannot mount).
add_test(NAME "a full disk stops a render with exit code 3, frames whole, and --resume completes it"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/faults/storage_test.sh $<TARGET_FILE:noisefarm>)
set_tests_properties("a full disk stops a render with exit code 3, frames whole, and --resume completes it"
                     PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300 LABELS faults)

# The installed package: a C++17 program outside the tree builds against it (find_package and
# pkg-config) and the prefix's Python imports it; CPack's four .debs pass lintian and, unpacked
# into a fresh root, run. A sanitized tree's consumer
# is built with the tree's own flags; its package is not made (a .deb comes from a plain build).
add_test(NAME "an installed noisefarm serves find_package, pkg-config and its own tool"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/install_test.sh ${PROJECT_BINARY_DIR}
                 ${CMAKE_CXX_COMPILER} "${CMAKE_CXX_FLAGS}" "${CMAKE_EXE_LINKER_FLAGS}")
set_tests_properties("an installed noisefarm serves find_package, pkg-config and its own tool"
                     PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300 LABELS install)
if(NOT CMAKE_CXX_FLAGS MATCHES "-fsanitize")
  add_test(NAME "the four Debian packages hold their parts, depend as Debian's do, pass lintian and run"
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/package_test.sh ${PROJECT_BINARY_DIR})
  set_tests_properties("the four Debian packages hold their parts, depend as Debian's do, pass lintian and run"
                       PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300 LABELS install)
  # Every figure docs/noise.md quotes from `noisefarm analyze` is what it measures now (a plain
  # build's job: the numbers do not depend on the sanitizers).
  add_test(NAME "docs/noise.md's measured rows are what noisefarm analyze measures now"
           COMMAND python3 ${PROJECT_SOURCE_DIR}/docs/update_analysis.py --check
                   $<TARGET_FILE:noisefarm>)
  set_tests_properties("docs/noise.md's measured rows are what noisefarm analyze measures now"
                       PROPERTIES TIMEOUT 300 LABELS docs)
endif()

# The Python module, through Debian's pytest (python3 -m pytest tests/python).
if(NOISEFARM_BUILD_PYTHON)
  add_test(NAME "python: the noisefarm module samples, renders and fails as the CLI does"
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
                   ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties("python: the noisefarm module samples, renders and fails as the CLI does"
                       PROPERTIES TIMEOUT 300 LABELS python ENVIRONMENT
                       "PYTHONPATH=${PROJECT_BINARY_DIR}/python;NOISEFARM_EXECUTABLE=$<TARGET_FILE:noisefarm>")
endif()

# The copies under golden/ must stay identical to the shared golden data, where it is present.
set(shared_golden ${PROJECT_SOURCE_DIR}/../shared/golden/public)
if(EXISTS ${shared_golden})
  file(GLOB golden_files RELATIVE ${shared_golden} ${shared_golden}/*.csv)
  foreach(name IN LISTS golden_files)
    add_test(NAME golden_copy_${name}
             COMMAND ${CMAKE_COMMAND} -E compare_files ${shared_golden}/${name}
                     ${NOISEFARM_GOLDEN_DIR}/${name})
  endforeach()
endif()
