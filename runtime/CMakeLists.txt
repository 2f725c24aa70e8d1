# libnoisefarm: device discovery, program generation and caching, jobs, rendering and output.
# A shared library whose public headers need only the C++ standard library: OpenCL, OpenEXR and
# the rest stay private to it (cmake/Install.cmake installs and exports it).
configure_file(include/noisefarm/version.h.in ${CMAKE_CURRENT_BINARY_DIR}/include/noisefarm/version.h)

add_library(noisefarm_runtime SHARED
  analysis/field_analyzer.cpp
  cl/device.cpp
  cl/fault_injection.cpp
  cl/program_cache.cpp
  error.cpp
  fft/real_fft.cpp
  fractal_registry.cpp
  frame_set.cpp
  function_registry.cpp
  hash.cpp
  image.cpp
  image/convolution_stage.cpp
  image/fourier_stages.cpp
  image/integral_stage.cpp
  image/midpoint_stage.cpp
  input/input_image.cpp
  job.cpp
  kernel_sources.cpp
  material_registry.cpp
  noise_registry.cpp
  output/atomic_file.cpp
  output/csv_writer.cpp
  output/exr_writer.cpp
  output/png_writer.cpp
  output/video_preview.cpp
  pattern.cpp
  ramp.cpp
  renderer.cpp
  sequence.cpp
  schema.cpp)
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
target_compile_features(noisefarm_runtime PUBLIC cxx_std_20)
target_compile_definitions(noisefarm_runtime PRIVATE CL_TARGET_OPENCL_VERSION=120)
# VkFFT's OpenCL backend, for fft/real_fft.cpp (the only file that includes vkFFT.h).
add_library(noisefarm_vkfft INTERFACE)
target_include_directories(noisefarm_vkfft SYSTEM INTERFACE ${NOISEFARM_VKFFT_INCLUDE_DIR})
target_compile_definitions(noisefarm_vkfft INTERFACE VKFFT_BACKEND=3 CL_TARGET_OPENCL_VERSION=120)
target_link_libraries(noisefarm_vkfft INTERFACE OpenCL::OpenCL)
# Debian's VkFFT 1.2 sets its OpenCL backend's maxComputeWorkGroupCount to UINT64_MAX and
# converts pow(2, log2(that)) = 2^64 back to uint64_t (dispatchEnhanced), undefined behaviour
# that x86 turns into 0 and clang's UndefinedBehaviorSanitizer reports at every transform. That
# one check is off for the file that includes it; every other check stays.
if(CMAKE_CXX_FLAGS MATCHES "fsanitize=[^ ]*undefined")
  set_source_files_properties(fft/real_fft.cpp PROPERTIES COMPILE_OPTIONS
                              -fno-sanitize=float-cast-overflow)
endif()

target_link_libraries(noisefarm_runtime
  PRIVATE noisefarm_strict_warnings noisefarm_vkfft fmt::fmt OpenCL::OpenCL OpenEXR::OpenEXR
          OpenEXR::OpenEXRCore PkgConfig::libdeflate toml11::toml11 PNG::PNG Threads::Threads
          nlohmann_json::nlohmann_json)
