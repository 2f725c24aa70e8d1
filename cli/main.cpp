// SPDX-License-Identifier: Apache-2.0
// The `noisefarm` executable: parses the command line and runs one subcommand. This is the only
// place that catches every exception, printing `ERROR: <message>` with the documented code.
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <csignal>
#include <cstdio>
#include <exception>

#include "commands/commands.h"
#include "noisefarm/error.h"
#include "noisefarm/fractal_registry.h"
#include "noisefarm/noise_registry.h"
#include "noisefarm/version.h"

namespace {

std::string footer() {
  std::string text =
      "\nExamples:\n"
      "  noisefarm render                                 48 looping frames of fire to ./out/\n"
      "  noisefarm render examples/perlin.toml --set output.width=1920 --set pattern.seed=7\n"
      "  noisefarm validate examples/perlin.toml          check a job without rendering\n"
      "  noisefarm render --set pattern.type=fbm --set pattern.octaves=auto \\\n"
      "      --set pattern.noise.type=simplex             fBm of simplex noise\n"
      "  echo 0.5,1.25,3 | noisefarm sample --noise perlin-improved\n"
      "  noisefarm devices --json                         list OpenCL devices for scripts\n"
      "  noisefarm farm slurm job.toml --chunks 8 --submit   render on a Slurm cluster\n"
      "  noisefarm bench                                  this machine's noise and EXR throughput\n"
      "  noisefarm analyze --noise simplex                spectrum, histogram, seams: "
      "analysis.png\n"
      "\nExit codes: 0 success, 1 render failure (retryable), 2 bad arguments or job (not\n"
      "retryable), 3 output I/O failure (disk full, permissions), 130/143 SIGINT/SIGTERM.\n"
      "Errors are printed as `ERROR: ...` on stderr.\n"
      "\nNoise types in this build:\n";
  for (const noisefarm::NoiseInfo& noise : noisefarm::noiseRegistry()) {
    text += fmt::format("  {:<20} {:<8} {}\n", noise.name,
                        fmt::format("{}D", fmt::join(noise.dimensions, "/")), noise.summary);
  }
  text += "\nFractals of any pointwise noise (its [pattern.noise] table):\n";
  for (const noisefarm::FractalInfo& fractal : noisefarm::fractalRegistry()) {
    text += fmt::format("  {:<20} {}\n", fractal.name, fractal.summary);
  }
  text += "\nDevices: run `noisefarm devices`. Job keys: run `noisefarm schema`.";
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
  app.footer(footer());
  app.set_version_flag("--version", noisefarm::kVersion);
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
      addRenderCommand(app, global),     addSampleCommand(app, global),
      addAnalyzeCommand(app, global),    addValidateCommand(app, global),
      addDevicesCommand(app, global),    addSchemaCommand(app, global),
      addPlotCommand(app, global),       addPreviewCommand(app, global),
      addFarmCommand(app, global),       addBenchCommand(app, global),
      addCompletionCommand(app, global), addManpageCommand(app, global),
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
