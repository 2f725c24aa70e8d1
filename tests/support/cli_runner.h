// SPDX-License-Identifier: Apache-2.0
// Runs the built `noisefarm` executable as a user would and captures what it prints.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace noisefarm::test {

struct CliResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

// Where the suite finds the noisefarm executable and the source tree: the build's paths, or
// $NOISEFARM_TEST_EXECUTABLE and $NOISEFARM_TEST_SOURCE_DIR, so that a suite built here runs
// from another checkout too (scripts/gpu-check.sh carries it to a machine with a GPU).
std::string executablePath();
std::filesystem::path sourceDir();

// Runs noisefarm with `args` in `working_dir` (default: the current one), feeding `input` on
// stdin, with `environment` ("NAME=value") added.
CliResult runCli(const std::vector<std::string>& args, const std::string& input = "",
                 const std::filesystem::path& working_dir = {},
                 const std::vector<std::string>& environment = {});

// Runs any program the same way (e.g. exrheader); exit code 127 when it cannot be started.
CliResult runProgram(const std::string& program, const std::vector<std::string>& args,
                     const std::string& input = "", const std::filesystem::path& working_dir = {},
                     const std::vector<std::string>& environment = {});

// A file's bytes; empty when it cannot be read.
std::string readFile(const std::filesystem::path& path);

// A fresh empty folder, removed with everything in it when the object goes.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }
  // Every file below the folder, relative to it, sorted.
  std::vector<std::string> files() const;

 private:
  std::filesystem::path path_;
};

}  // namespace noisefarm::test
