# SPDX-License-Identifier: Apache-2.0
# noisefarm: procedural noise and turbulence as OpenCL kernels, rendered to OpenEXR sequences.
cmake_minimum_required(VERSION 3.25)
project(noisefarm VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Procedural noise and turbulence on every OpenCL device, rendered to OpenEXR")

option(NOISEFARM_BUILD_TESTS "Build the Catch2 test suite" ON)
option(NOISEFARM_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(NOISEFARM_WERROR "Treat compiler warnings as errors" OFF)
option(NOISEFARM_BUILD_FUZZERS "Build the libFuzzer targets (clang; the asan preset)" OFF)
option(NOISEFARM_BUILD_PYTHON "Build the Python module (pybind11)" ON)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)

# The asan preset turns it off: clang 14 through Debian 12's ccache fails on this code
# (garbled preprocessor input), which plain clang compiles.
option(NOISEFARM_CCACHE "Compile through ccache where it is installed" ON)
find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM AND NOISEFARM_CCACHE)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

add_library(noisefarm_warnings INTERFACE)
target_compile_options(noisefarm_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
                       -Wnon-virtual-dtor
                       # designated initialisers leave the defaulted members out on purpose
                       -Wno-missing-field-initializers
                       $<$<BOOL:${NOISEFARM_WERROR}>:-Werror>)
# The library and the CLI also reject silent narrowing; tests mix int and float freely.
add_library(noisefarm_strict_warnings INTERFACE)
target_compile_options(noisefarm_strict_warnings INTERFACE -Wconversion -Wno-sign-conversion)
target_link_libraries(noisefarm_strict_warnings INTERFACE noisefarm_warnings)

find_package(OpenCL REQUIRED)
find_package(OpenEXR 3.1 REQUIRED CONFIG)
find_package(fmt REQUIRED CONFIG)
find_package(toml11 REQUIRED CONFIG)
find_package(nlohmann_json REQUIRED CONFIG)
find_package(CLI11 REQUIRED CONFIG)
find_package(PNG REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(libdeflate REQUIRED IMPORTED_TARGET libdeflate)
# The figures of `plot` and `analyze`: their lines, axes and text (the command-line tool only).
pkg_check_modules(Cairo REQUIRED IMPORTED_TARGET cairo)
find_package(Threads REQUIRED)
# Optional: output.colorspace and preview.view through a studio's OpenColorIO config ($OCIO).
# Debian's package puts its CMake config straight in /usr/share/cmake, where find_package does
# not look, so it is found through its pkg-config file.
pkg_check_modules(OpenColorIO IMPORTED_TARGET OpenColorIO>=2.1)
find_file(NOISEFARM_CLHPP CL/opencl.hpp REQUIRED)
if(NOISEFARM_BUILD_PYTHON)
  # Debian's Python, whose packages (NumPy, pytest) setup.sh installs, rather than whichever
  # python3 comes first on PATH (a pyenv or virtualenv one has none of them).
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
  find_package(pybind11 REQUIRED CONFIG)
endif()
# VkFFT (Debian libvkfft-dev) is one header and ships no CMake config.
find_path(NOISEFARM_VKFFT_INCLUDE_DIR vkFFT.h REQUIRED)

# Debian's multiarch layout (lib/x86_64-linux-gnu) under any prefix, not only /usr, so that the
# packages made from any tree are what Debian's cross-compilers and ld.so.conf expect.
if(CMAKE_LIBRARY_ARCHITECTURE)
  set(CMAKE_INSTALL_LIBDIR lib/${CMAKE_LIBRARY_ARCHITECTURE} CACHE PATH "Object code libraries")
endif()
include(GNUInstallDirs)
include(cmake/EmbedKernels.cmake)
# Installed programs find libnoisefarm beside them, wherever the prefix is.
set(CMAKE_INSTALL_RPATH $ORIGIN/../${CMAKE_INSTALL_LIBDIR})

add_subdirectory(runtime)
add_subdirectory(cli)
if(NOISEFARM_BUILD_PYTHON)
  add_subdirectory(python)
endif()
include(cmake/Install.cmake)

if(NOISEFARM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(NOISEFARM_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(NOISEFARM_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()
