// SPDX-License-Identifier: Apache-2.0
// Options shared by every subcommand, and the root command's help.
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cstdio>

#include "commands/commands.h"
#include "noisefarm/environment.h"
#include "noisefarm/error.h"
#include "noisefarm/fractal_registry.h"
#include "noisefarm/noise_registry.h"

namespace noisefarm::cli {

double GlobalOptions::millisecondsSinceStart() const {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started)
      .count();
}

std::vector<Device> GlobalOptions::openChosenDevices() const {
  // A sub-device's id ("0:0.1") names its parent to open, and itself after the split.
  std::vector<std::string> parents;
  for (const std::string& id : devices) {
    const std::string parent = id.substr(0, id.find('.'));
    if (std::find(parents.begin(), parents.end(), parent) == parents.end()) {
      parents.push_back(parent);
    }
  }
  std::vector<Device> opened = openDevices(parents);
  if (cpu_units > 0) {
    opened = splitCpuDevices(opened, cpu_units);
    std::vector<Device> named;
    for (const Device& device : opened) {
      const std::string& id = device.info().id;
      const bool wanted =
          devices.empty() || std::any_of(devices.begin(), devices.end(), [&](const auto& want) {
            return want == id || want == id.substr(0, id.find('.'));
          });
      if (wanted) named.push_back(device);
    }
    for (const std::string& want : devices) {
      if (std::none_of(named.begin(), named.end(), [&](const Device& d) {
            return d.info().id == want || d.info().id.starts_with(want + ".");
          })) {
        throw JobError("", "--device",
                       fmt::format("no device '{}' after --cpu-units {} (see `noisefarm "
                                   "--cpu-units {} devices`)",
                                   want, cpu_units, cpu_units));
      }
    }
    opened = std::move(named);
  } else if (std::any_of(devices.begin(), devices.end(),
                         [](const std::string& id) { return id.find('.') != std::string::npos; })) {
    throw JobError("", "--device", "a sub-device id (P:D.K) needs --cpu-units");
  }
  if (device_types == "all") return opened;
  std::vector<Device> chosen;
  std::string others;
  for (const Device& device : opened) {
    if (device.info().type == device_types) {
      chosen.push_back(device);
    } else {
      others += fmt::format(" {} ({})", device.info().id, device.info().type);
    }
  }
  if (chosen.empty()) {
    throw JobError("", "--devices",
                   fmt::format("no {} device among those chosen:{}; use cpu | gpu | all",
                               device_types, others));
  }
  return chosen;
}

void GlobalOptions::trace(const std::string& message) const {
  if (verbose)
    std::fprintf(stderr, "[%9.1f ms] %s\n", millisecondsSinceStart(), printable(message).c_str());
}

void GlobalOptions::warn(const std::string& message) {
  std::fprintf(stderr, "WARNING: %s\n", printable(message).c_str());
}

std::string rootFooter(bool sections) {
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
      "\nErrors are printed as `ERROR: ...` on stderr.";
  if (sections) text += " Exit codes:\n" + exitCodesText();
  text += "\nNoise types in this build:\n";
  for (const NoiseInfo& noise : noiseRegistry()) {
    text += fmt::format("  {:<20} {:<8} {}\n", noise.name,
                        fmt::format("{}D", fmt::join(noise.dimensions, "/")), noise.summary);
  }
  text += "\nFractals of any pointwise noise (its [pattern.noise] table):\n";
  for (const FractalInfo& fractal : fractalRegistry()) {
    text += fmt::format("  {:<20} {}\n", fractal.name, fractal.summary);
  }
  text += "\nDevices: run `noisefarm devices`. Job keys: run `noisefarm schema`.\n";
  if (sections) {
    text += "\nEnvironment:\n" + entriesText(environmentVariables()) + "\nFiles:\n" +
            entriesText(keptFiles());
  }
  return text;
}

}  // namespace noisefarm::cli
