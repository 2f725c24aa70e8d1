# SPDX-License-Identifier: Apache-2.0
# A program outside the noisefarm tree, as a user's would be: it finds the installed package.
cmake_minimum_required(VERSION 3.25)
project(noisefarm_consumer LANGUAGES CXX)
find_package(noisefarm 0.1 REQUIRED CONFIG)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE noisefarm::noisefarm)
