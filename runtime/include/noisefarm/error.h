// SPDX-License-Identifier: Apache-2.0
// The exceptions the runtime throws; each maps to one of the CLI's documented exit codes.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>

#include "noisefarm/span.h"

namespace noisefarm {

// Exit codes shared by the CLI, farm scripts and docs/farm.md.
enum class ExitCode : int {
  kSuccess = 0,
  kRenderFailure = 1,  // device or kernel failure: worth retrying elsewhere
  kBadInput = 2,       // bad arguments or job: retrying cannot help
  kOutputFailure = 3,  // the output could not be written (disk full, permissions)
};

// What each exit code means and whether a farm should retry: the one table that README.md,
// docs/farm.md, docs/reliability.md, `render --help` and the manual page show (a test compares
// them). Signals' codes (128 + the signal) close it.
struct ExitCodeMeaning {
  const char* code;  // "0", or "129 / 130 / 143"
  const char* meaning;
  const char* retry;
};
Span<const ExitCodeMeaning> exitCodeMeanings();
// The table in Markdown, as the docs show it.
std::string exitCodesMarkdown();
// The table as plain lines ("  2    bad job ... (retry: no)"), for --help and the manual page.
std::string exitCodesText();

class Error : public std::runtime_error {
 public:
  Error(const std::string& message, ExitCode code) : std::runtime_error(message), code_(code) {}
  ExitCode exitCode() const noexcept { return code_; }

 private:
  ExitCode code_;
};

// A failed OpenCL call: the call, its status name and what was being done.
class ClError : public Error {
 public:
  ClError(int status, const std::string& call, const std::string& context);
  int status() const noexcept { return status_; }

 private:
  int status_;
};

// A program that did not build: the device, the options and the compiler's log.
class BuildError : public Error {
 public:
  BuildError(const std::string& device, const std::string& options, const std::string& log);
};

// A bad job file, key or command-line value. `where` is "file:line" when known.
class JobError : public Error {
 public:
  JobError(const std::string& where, const std::string& key, const std::string& message);
  const std::string& where() const noexcept { return where_; }  // "file:line", or empty
  const std::string& key() const noexcept { return key_; }
  const std::string& message() const noexcept { return message_; }

 private:
  std::string where_;
  std::string key_;
  std::string message_;
};

// An output file that could not be written.
class IoError : public Error {
 public:
  IoError(const std::string& path, const std::string& what);
};

// `text` with its control characters escaped (a newline as \n, ESC as \x1b): what noisefarm
// prints of a string from a job, a file or the environment, so that none can forge a line of a
// farm's log ("ERROR: ...", "Progress: ...") or move a terminal's cursor.
std::string printable(std::string_view text);

// The name of an OpenCL status code, e.g. "CL_OUT_OF_RESOURCES".
const char* clStatusName(int status);

}  // namespace noisefarm
