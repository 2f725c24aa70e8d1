# The `noisefarm` command-line tool.
add_executable(noisefarm
  main.cpp
  commands/bench.cpp
  commands/devices.cpp
  commands/farm.cpp
  commands/global_options.cpp
  commands/job_options.cpp
  commands/plot.cpp
  commands/point_reader.cpp
  commands/previews.cpp
  commands/render.cpp
  commands/sample.cpp
  commands/schema.cpp
  commands/validate.cpp)
target_include_directories(noisefarm PRIVATE .)
target_link_libraries(noisefarm PRIVATE noisefarm::runtime noisefarm_strict_warnings CLI11::CLI11
                      fmt::fmt nlohmann_json::nlohmann_json)
