// `noisefarm devices`: every OpenCL device with its stable id, as a table or as JSON.
#include <fmt/format.h>

#include <nlohmann/json.hpp>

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
              nlohmann::json list = nlohmann::json::array();
              for (const DeviceInfo& d : devices) {
                list.push_back({{"id", d.id},
                                {"platform", d.platform},
                                {"name", d.name},
                                {"type", d.type},
                                {"vendor", d.vendor},
                                {"driver_version", d.driver_version},
                                {"opencl_c_version", d.opencl_c_version},
                                {"compute_units", d.compute_units},
                                {"global_memory_bytes", d.global_memory},
                                {"max_allocation_bytes", d.max_allocation},
                                {"max_work_group_size", d.max_work_group_size},
                                {"lanes", d.lanes}});
              }
              fmt::print("{}\n", list.dump(2));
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
