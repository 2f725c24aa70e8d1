// SPDX-License-Identifier: Apache-2.0
// Options shared by every subcommand.
#include <fmt/format.h>

#include <algorithm>
#include <cstdio>

#include "commands/commands.h"
#include "noisefarm/error.h"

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

}  // namespace noisefarm::cli
