# SPDX-License-Identifier: Apache-2.0
# The `noisefarm` command-line tool.
add_executable(noisefarm
  main.cpp
  commands/analyze.cpp
  commands/bench.cpp
  commands/canvas.cpp
  commands/completion.cpp
  commands/devices.cpp
  commands/farm.cpp
  commands/global_options.cpp
  commands/job_options.cpp
  commands/manpage.cpp
  commands/plot.cpp
  commands/point_reader.cpp
  commands/previews.cpp
  commands/progress.cpp
  commands/render.cpp
  commands/render_flags.cpp
  commands/sample.cpp
  commands/schema.cpp
  commands/stop_signal.cpp
  commands/validate.cpp
  commands/warm.cpp)
target_include_directories(noisefarm PRIVATE .)
target_link_libraries(noisefarm PRIVATE noisefarm::runtime noisefarm_strict_warnings CLI11::CLI11
                      fmt::fmt nlohmann_json::nlohmann_json PkgConfig::Cairo)

# noisefarm(1) and the bash completion script, made by the built program from its own command
# line definition (`noisefarm manpage`, `noisefarm completion bash`); cmake/Install.cmake
# installs them, the manual compressed as Debian's policy asks (gzip -9n: no name, no time).
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/noisefarm.1 ${CMAKE_CURRENT_BINARY_DIR}/noisefarm.1.gz
         ${CMAKE_CURRENT_BINARY_DIR}/noisefarm.bash
  COMMAND sh -c "'$<TARGET_FILE:noisefarm>' manpage > noisefarm.1"
  COMMAND gzip -9nkf noisefarm.1
  COMMAND sh -c "'$<TARGET_FILE:noisefarm>' completion bash > noisefarm.bash"
  DEPENDS noisefarm
  COMMENT "Writing noisefarm(1) and the bash completion from the program"
  VERBATIM)
add_custom_target(noisefarm_manual ALL
                  DEPENDS ${CMAKE_CURRENT_BINARY_DIR}/noisefarm.1 ${CMAKE_CURRENT_BINARY_DIR}/noisefarm.bash)
