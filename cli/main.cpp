// SPDX-License-Identifier: Apache-2.0
// The `noisefarm` executable: parses the command line and runs one subcommand. This is the only
// place that catches every exception, printing `ERROR: <message>` with the documented code.
#include <fmt/format.h>

#include <algorithm>
#include <csignal>
#include <cstdio>
#include <exception>

#include "commands/commands.h"
#include "noisefarm/device.h"
#include "noisefarm/error.h"
#include "noisefarm/output.h"
#include "noisefarm/version.h"

namespace {

// What a bug report needs: the version and commit, the libraries as loaded, and every OpenCL
// platform with its version (PoCL's names its own), one line each. The first line is
// "noisefarm VERSION", which scripts read.
std::string versionText() {
  const std::string ocio = noisefarm::openColorIoVersion();
  std::string text =
      fmt::format("noisefarm {}\ncommit {}\nOpenEXR {}\nOpenColorIO {}", noisefarm::kVersion,
                  noisefarm::kCommit, noisefarm::openExrVersion(), ocio.empty() ? "none" : ocio);
  std::vector<std::string> platforms;
  for (const noisefarm::DeviceInfo& device : noisefarm::listDevices()) {
    const std::string line = fmt::format(
        "\nOpenCL platform {}: {} ({})", device.id.substr(0, device.id.find(':')),
        noisefarm::printable(device.platform), noisefarm::printable(device.platform_version));
    if (std::find(platforms.begin(), platforms.end(), line) == platforms.end()) {
      platforms.push_back(line);
      text += line;
    }
  }
  if (platforms.empty()) text += "\nOpenCL: no platform found";
  return text;
}

int run(int argc, char** argv) {
  using noisefarm::ExitCode;
  // A preview encoder that exits early must not kill the render with SIGPIPE: its pipe's
  // write fails instead, and the preview reports why.
  std::signal(SIGPIPE, SIG_IGN);
  noisefarm::cli::GlobalOptions global;
  CLI::App app{fmt::format("noisefarm {}: procedural noise and turbulence rendered on every "
                           "OpenCL device to OpenEXR sequences",
                           noisefarm::kVersion),
               "noisefarm"};
  app.footer(noisefarm::cli::rootFooter(/*sections=*/true));
  app.set_version_flag("--version", versionText,
                       "print the version and commit, the OpenEXR and OpenColorIO libraries and "
                       "the OpenCL platforms it runs with");
  app.require_subcommand(1);
  app.fallthrough();
  app.add_option(
         "--device", global.devices,
         "OpenCL device to use, repeatable (ids: `noisefarm devices`); default: every device")
      ->type_name("ID");
  app.add_option("--devices", global.device_types,
                 "which kinds of device to use: cpu, gpu or all (default); with --device, of "
                 "those")
      ->check(CLI::IsMember({"cpu", "gpu", "all"}));
  app.add_option("--cpu-units", global.cpu_units,
                 "split each CPU device into sub-devices of this many compute units, rendering "
                 "side by side (units left over stay free for encoding)")
      ->type_name("N")
      ->check(CLI::PositiveNumber);
  app.add_flag("-v,--verbose", global.verbose, "print timings and details on stderr");
  app.add_flag("-q,--quiet", global.quiet, "print nothing but errors");

  std::vector<noisefarm::cli::Command> commands = {
      addRenderCommand(app, global),  addSampleCommand(app, global),
      addAnalyzeCommand(app, global), addValidateCommand(app, global),
      addDevicesCommand(app, global), addSchemaCommand(app, global),
      addPlotCommand(app, global),    addPreviewCommand(app, global),
      addFarmCommand(app, global),    addWarmCommand(app, global),
      addBenchCommand(app, global),   addCompletionCommand(app, global),
      addManpageCommand(app, global),
  };

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& help) {
    return app.exit(help);
  } catch (const CLI::CallForAllHelp& help) {
    return app.exit(help);
  } catch (const CLI::CallForVersion& version) {
    return app.exit(version);
  } catch (const CLI::ParseError& error) {
    std::fprintf(stderr, "ERROR: %s\nRun `noisefarm --help` for usage.\n",
                 noisefarm::printable(error.what()).c_str());
    return static_cast<int>(ExitCode::kBadInput);
  }

  try {
    for (const noisefarm::cli::Command& command : commands) {
      if (command.app->parsed()) return command.run();
    }
    return static_cast<int>(ExitCode::kBadInput);
  } catch (const noisefarm::Error& error) {
    std::fprintf(stderr, "ERROR: %s\n", noisefarm::printable(error.what()).c_str());
    return static_cast<int>(error.exitCode());
  }
}

}  // namespace

int main(int argc, char** argv) {
  // Anything else (setting up the command line included) is a failure with its message.
  try {
    return run(argc, argv);
  } catch (const std::exception& error) {
    std::fprintf(stderr, "ERROR: %s\n", noisefarm::printable(error.what()).c_str());
  } catch (...) {
    std::fprintf(stderr, "ERROR: unknown failure\n");
  }
  return static_cast<int>(noisefarm::ExitCode::kRenderFailure);
}
