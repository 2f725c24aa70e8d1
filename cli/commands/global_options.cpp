// Options shared by every subcommand.
#include <fmt/format.h>

#include <cstdio>

#include "commands/commands.h"
#include "noisefarm/error.h"

namespace noisefarm::cli {

double GlobalOptions::millisecondsSinceStart() const {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started)
      .count();
}

std::vector<Device> GlobalOptions::openChosenDevices() const {
  std::vector<Device> opened = openDevices(devices);
  if (cpu_units > 0) opened = splitCpuDevices(opened, cpu_units);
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
  if (verbose) std::fprintf(stderr, "[%9.1f ms] %s\n", millisecondsSinceStart(), message.c_str());
}

}  // namespace noisefarm::cli
