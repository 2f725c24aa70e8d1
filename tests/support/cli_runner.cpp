// SPDX-License-Identifier: Apache-2.0
// Child-process plumbing for the CLI tests.
#include "support/cli_runner.h"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace noisefarm::test {

std::string readFile(const std::filesystem::path& path) {
  std::ifstream file(path, std::ios::binary);
  std::ostringstream text;
  text << file.rdbuf();
  return text.str();
}

CliResult runProgram(const std::string& program, const std::vector<std::string>& args,
                     const std::string& input, const std::filesystem::path& working_dir,
                     const std::vector<std::string>& environment) {
  TempDir io;
  const std::filesystem::path in = io.path() / "stdin", out = io.path() / "stdout",
                              err = io.path() / "stderr";
  std::ofstream(in, std::ios::binary) << input;
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid == 0) {
    if (!working_dir.empty() && ::chdir(working_dir.c_str()) != 0) ::_exit(126);
    ::dup2(::open(in.c_str(), O_RDONLY), 0);
    ::dup2(::open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644), 1);
    ::dup2(::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644), 2);
    for (const std::string& variable : environment) ::putenv(const_cast<char*>(variable.c_str()));
    std::vector<char*> argv;
    argv.push_back(const_cast<char*>(program.c_str()));
    for (const std::string& arg : args) argv.push_back(const_cast<char*>(arg.c_str()));
    argv.push_back(nullptr);
    ::execvp(program.c_str(), argv.data());
    ::_exit(127);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  CliResult result;
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  result.out = readFile(out);
  result.err = readFile(err);
  return result;
}

std::string executablePath() {
  const char* path = std::getenv("NOISEFARM_TEST_EXECUTABLE");
  return path != nullptr ? path : NOISEFARM_EXECUTABLE;
}

std::filesystem::path sourceDir() {
  const char* path = std::getenv("NOISEFARM_TEST_SOURCE_DIR");
  return path != nullptr ? path : NOISEFARM_SOURCE_DIR;
}

CliResult runCli(const std::vector<std::string>& args, const std::string& input,
                 const std::filesystem::path& working_dir,
                 const std::vector<std::string>& environment) {
  return runProgram(executablePath(), args, input, working_dir, environment);
}

TempDir::TempDir() {
  std::string pattern = (std::filesystem::temp_directory_path() / "noisefarm-test-XXXXXX").string();
  if (::mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
  path_ = pattern;
}

TempDir::~TempDir() {
  std::error_code ignored;
  std::filesystem::remove_all(path_, ignored);
}

std::vector<std::string> TempDir::files() const {
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(path_)) {
    if (entry.is_regular_file()) {
      names.push_back(std::filesystem::relative(entry.path(), path_).string());
    }
  }
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace noisefarm::test
