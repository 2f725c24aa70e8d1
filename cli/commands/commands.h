// The subcommands of `noisefarm`: each file under cli/commands/ adds one to the application.
#pragma once

#include <CLI/CLI.hpp>

#include <chrono>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace noisefarm::cli {

// Options that apply to every subcommand.
struct GlobalOptions {
  std::vector<std::string> devices;  // --device, repeatable; empty: every device
  bool verbose = false;
  bool quiet = false;
  std::chrono::steady_clock::time_point started = std::chrono::steady_clock::now();

  double millisecondsSinceStart() const;
  // A line on stderr with the time since start-up, when --verbose.
  void trace(const std::string& message) const;
};

struct Command {
  CLI::App* app = nullptr;
  std::function<int()> run;  // returns the exit code
};

Command addDevicesCommand(CLI::App& parent, const GlobalOptions& global);
Command addSampleCommand(CLI::App& parent, const GlobalOptions& global);
Command addRenderCommand(CLI::App& parent, const GlobalOptions& global);
Command addValidateCommand(CLI::App& parent, const GlobalOptions& global);
Command addSchemaCommand(CLI::App& parent, const GlobalOptions& global);
Command addPlotCommand(CLI::App& parent, const GlobalOptions& global);

}  // namespace noisefarm::cli
