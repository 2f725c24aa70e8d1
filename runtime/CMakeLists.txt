# SPDX-License-Identifier: Apache-2.0
# libnoisefarm: device discovery, program generation and caching, jobs, rendering and output.
# A shared library whose public headers need only the C++ standard library: OpenCL, OpenEXR and
# the rest stay private to it (cmake/Install.cmake installs and exports it).
# The commit, for --version: a bug report names the build exactly.
execute_process(COMMAND git -C ${PROJECT_SOURCE_DIR} describe --always --dirty --abbrev=12
                OUTPUT_VARIABLE NOISEFARM_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE
                ERROR_QUIET RESULT_VARIABLE git_failed)
if(git_failed OR NOT NOISEFARM_COMMIT)
  set(NOISEFARM_COMMIT unknown)
endif()
configure_file(include/noisefarm/version.h.in ${CMAKE_CURRENT_BINARY_DIR}/include/noisefarm/version.h)

add_library(noisefarm_runtime SHARED
  # One folder a layer, each using only the layers before it (docs/architecture.md).
  # core: errors, hashing, typed keys, frame sets, atomic files, frame locks, host frames
  core/atomic_file.cpp core/bounded_read.cpp core/error.cpp core/frame_set.cpp core/hash.cpp
  core/frame_buffer.cpp core/frame_lock.cpp
  core/environment.cpp core/schema.cpp
  # cl: devices, kernel sources, program cache, FFTs
  cl/device.cpp cl/fault_injection.cpp cl/kernel_sources.cpp cl/program_cache.cpp cl/real_fft.cpp
  cl/status.cpp
  # io: files in and out
  io/color_management.cpp io/csv_writer.cpp io/exr_writer.cpp io/input_image.cpp
  io/png_writer.cpp io/temporaries.cpp io/video_preview.cpp
  # registries: what noises, fractals, functions, materials and ramps exist
  registries/convolution_filter.cpp registries/fractal_registry.cpp
  registries/function_registry.cpp registries/material_registry.cpp registries/noise_registry.cpp
  registries/ramp_registry.cpp
  # pattern: node trees, a file per node kind, and the code they generate
  pattern/blend_node.cpp pattern/fractal_node.cpp pattern/function_node.cpp pattern/image_node.cpp
  pattern/material_node.cpp pattern/modulate_node.cpp pattern/node_types.cpp
  pattern/noise_node.cpp pattern/pattern.cpp pattern/source_writer.cpp pattern/warp_node.cpp
  # job: job files read and checked
  job/job.cpp job/job_files.cpp job/job_schema.cpp job/pattern_reader.cpp job/toml_bounds.cpp job/toml_values.cpp
  # render: frames on one device
  render/field_analyzer.cpp render/frame_renderer.cpp render/stages/convolution_stage.cpp
  render/stages/fourier_stages.cpp render/stages/integral_stage.cpp
  render/stages/midpoint_stage.cpp render/stages/stage_list.cpp render/warm.cpp
  # schedule: sequences on many devices
  schedule/faulty_source.cpp schedule/render_sequence.cpp schedule/render_session.cpp
  schedule/scheduler.cpp)
add_library(noisefarm::runtime ALIAS noisefarm_runtime)
# 0.x: the ABI changes with every minor version, so the soname carries both.
set_target_properties(noisefarm_runtime PROPERTIES
  OUTPUT_NAME noisefarm EXPORT_NAME noisefarm
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
noisefarm_embed_kernels(noisefarm_runtime)

target_include_directories(noisefarm_runtime
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
         $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
         $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE . ${NOISEFARM_KERNEL_DIR})
# The library is C++20 (CMAKE_CXX_STANDARD); its headers ask only C++17 of their includers, the
# VFX Reference Platform's standard that Nuke, Houdini and Maya plugins are built with.
target_compile_features(noisefarm_runtime PUBLIC cxx_std_17)
target_compile_definitions(noisefarm_runtime PRIVATE CL_TARGET_OPENCL_VERSION=120)
if(OpenColorIO_FOUND)
  target_link_libraries(noisefarm_runtime PRIVATE PkgConfig::OpenColorIO)
  target_compile_definitions(noisefarm_runtime PRIVATE NOISEFARM_HAS_OCIO)
endif()
# VkFFT's OpenCL backend, for cl/real_fft.cpp (the only file that includes vkFFT.h).
add_library(noisefarm_vkfft INTERFACE)
target_include_directories(noisefarm_vkfft SYSTEM INTERFACE ${NOISEFARM_VKFFT_INCLUDE_DIR})
target_compile_definitions(noisefarm_vkfft INTERFACE VKFFT_BACKEND=3 CL_TARGET_OPENCL_VERSION=120)
target_link_libraries(noisefarm_vkfft INTERFACE OpenCL::OpenCL)
# Debian's VkFFT 1.2 sets its OpenCL backend's maxComputeWorkGroupCount to UINT64_MAX and
# converts pow(2, log2(that)) = 2^64 back to uint64_t (dispatchEnhanced), undefined behaviour
# that x86 turns into 0 and clang's UndefinedBehaviorSanitizer reports at every transform. That
# one check is off for the file that includes it; every other check stays.
if(CMAKE_CXX_FLAGS MATCHES "fsanitize=[^ ]*undefined")
  set_source_files_properties(cl/real_fft.cpp PROPERTIES COMPILE_OPTIONS
                              -fno-sanitize=float-cast-overflow)
endif()

target_link_libraries(noisefarm_runtime
  PRIVATE noisefarm_strict_warnings noisefarm_vkfft fmt::fmt OpenCL::OpenCL OpenEXR::OpenEXR
          OpenEXR::OpenEXRCore PkgConfig::libdeflate toml11::toml11 PNG::PNG Threads::Threads
          nlohmann_json::nlohmann_json)
