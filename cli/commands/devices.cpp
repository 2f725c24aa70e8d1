// SPDX-License-Identifier: Apache-2.0
// `noisefarm devices`: every OpenCL device with its stable id, as a table or as JSON.
#include <fmt/format.h>

#include "commands/commands.h"
#include "noisefarm/device.h"

namespace noisefarm::cli {

Command addDevicesCommand(CLI::App& parent, const GlobalOptions& global) {
  auto json = std::make_shared<bool>(false);
  CLI::App* app = parent.add_subcommand("devices", "List the OpenCL devices noisefarm can use");
  app->add_flag("--json", *json, "print JSON instead of a table");
  app->footer("\nExample:\n  noisefarm devices --json | jq -r '.[].id'");
  return {app, [json, &global] {
            std::vector<DeviceInfo> devices = listDevices();
            if (!global.devices.empty() || global.device_types != "all" || global.cpu_units > 0) {
              // Show what --device and --devices select, with the same errors as every other
              // command: the devices a job would use.
              std::vector<DeviceInfo> selected;
              for (const Device& device : global.openChosenDevices()) {
                selected.push_back(device.info());
              }
              devices = std::move(selected);
            }
            if (*json) {
              fmt::print("{}\n", devicesJson(devices));
              return 0;
            }
            if (devices.empty()) {
              fmt::print("no OpenCL device found (install pocl-opencl-icd or a GPU driver)\n");
              return 0;
            }
            fmt::print("{:<5} {:<5} {:>5} {:>10} {:>10}  {:<18} {:<30} {}\n", "ID", "TYPE", "CUs",
                       "MEMORY", "MAX ALLOC", "OPENCL C", "NAME", "PLATFORM");
            for (const DeviceInfo& d : devices) {
              fmt::print("{:<5} {:<5} {:>5} {:>6} MiB {:>6} MiB  {:<18} {:<30} {}\n", d.id, d.type,
                         d.compute_units, d.global_memory >> 20, d.max_allocation >> 20,
                         d.opencl_c_version, d.name, d.platform);
            }
            return 0;
          }};
}

}  // namespace noisefarm::cli
