// SPDX-License-Identifier: Apache-2.0
// The subcommands of `noisefarm`: each file under cli/commands/ adds one to the application.
#pragma once

#include <CLI/CLI.hpp>

#include <chrono>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "noisefarm/device.h"
#include "noisefarm/schema.h"

namespace noisefarm::cli {

// The root command's --help footer: examples, the noise and fractal types and, with `sections`,
// what the manual has sections of its own for: the exit codes, environment variables and files.
std::string rootFooter(bool sections);

// Options that apply to every subcommand.
struct GlobalOptions {
  std::vector<std::string> devices;  // --device, repeatable; empty: every device
  std::string device_types = "all";  // --devices: cpu | gpu | all
  unsigned cpu_units = 0;            // --cpu-units: split CPUs into sub-devices this big
  bool verbose = false;
  bool quiet = false;
  std::chrono::steady_clock::time_point started = std::chrono::steady_clock::now();

  double millisecondsSinceStart() const;
  // Opens the devices --device and --devices choose. Throws JobError when they choose none.
  std::vector<Device> openChosenDevices() const;
  // A line on stderr with the time since start-up, when --verbose.
  void trace(const std::string& message) const;
  // A "WARNING: " line on stderr, whatever --quiet says.
  static void warn(const std::string& message);
};

struct Command {
  CLI::App* app = nullptr;
  std::function<int()> run;  // returns the exit code
};

// The subcommands of `app` a user can type (CLI11 also keeps unnamed option groups there), for
// the man page and the completion script.
inline std::vector<const CLI::App*> namedSubcommands(const CLI::App& app) {
  return app.get_subcommands([](const CLI::App* sub) { return !sub->get_name().empty(); });
}

Command addDevicesCommand(CLI::App& parent, const GlobalOptions& global);
Command addSampleCommand(CLI::App& parent, const GlobalOptions& global);
Command addAnalyzeCommand(CLI::App& parent, const GlobalOptions& global);
Command addRenderCommand(CLI::App& parent, const GlobalOptions& global);
Command addValidateCommand(CLI::App& parent, const GlobalOptions& global);
Command addSchemaCommand(CLI::App& parent, const GlobalOptions& global);
Command addPlotCommand(CLI::App& parent, const GlobalOptions& global);
Command addPreviewCommand(CLI::App& parent, const GlobalOptions& global);
Command addFarmCommand(CLI::App& parent, const GlobalOptions& global);
Command addBenchCommand(CLI::App& parent, const GlobalOptions& global);
Command addWarmCommand(CLI::App& parent, const GlobalOptions& global);
Command addCompletionCommand(CLI::App& parent, const GlobalOptions& global);
Command addManpageCommand(CLI::App& parent, const GlobalOptions& global);

}  // namespace noisefarm::cli
