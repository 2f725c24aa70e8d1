# SPDX-License-Identifier: Apache-2.0
# A program outside the noisefarm tree, as a user's would be: it finds the installed package. It
# is C++17, as the plugins of the VFX Reference Platform's applications are.
cmake_minimum_required(VERSION 3.25)
project(noisefarm_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
find_package(noisefarm 0.1 REQUIRED CONFIG)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE noisefarm::noisefarm)
