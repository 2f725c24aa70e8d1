// SPDX-License-Identifier: Apache-2.0
// OpenCL device discovery and the devices a job runs on.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "noisefarm/span.h"

namespace noisefarm {

struct DeviceInfo {
  std::string id;  // "P:D", platform and device index: stable while the installed ICDs are
  std::string platform;
  std::string platform_version;  // e.g. "OpenCL 3.0 PoCL 3.1+debian Linux, ..."
  std::string name;
  std::string type;  // "cpu", "gpu", "accelerator" or "other"
  std::string vendor;
  std::string driver_version;
  std::string opencl_c_version;  // e.g. "OpenCL C 1.2 pocl"
  unsigned compute_units = 0;
  std::uint64_t global_memory = 0;   // bytes
  std::uint64_t max_allocation = 0;  // bytes
  std::size_t max_work_group_size = 0;
  bool host_unified_memory = false;  // the device's memory is the host's (CPUs, integrated GPUs)
  // Pixels a work-item renders where the pattern allows (kernels/common/lanes.h): a CPU's
  // preferred float vector width (16 with AVX-512 under PoCL), 1 on GPUs, whose work-items are
  // already lanes of their hardware's vectors. $NOISEFARM_DEVICE_FORM=gpu gives every device a
  // discrete GPU's form (lanes 1, no unified memory), =cpu a CPU's (16 lanes): for tests.
  int lanes = 1;
};

// Every device of every OpenCL platform, in platform then device order. An empty list when no
// platform is installed.
std::vector<DeviceInfo> listDevices();

// The devices as a JSON array of objects, one key a field ("global_memory_bytes", ...): what
// `noisefarm devices --json` prints and the Python module's devices() returns.
std::string devicesJson(Span<const DeviceInfo> devices);

// One opened device: its context, an in-order queue and the programs built for it. Cheap to
// copy; copies share the device.
class Device {
 public:
  const DeviceInfo& info() const;

  struct Impl;
  Impl& impl() const { return *impl_; }
  explicit Device(std::shared_ptr<Impl> impl) : impl_(std::move(impl)) {}

 private:
  std::shared_ptr<Impl> impl_;
};

// Opens the devices with the given ids, or every device when `ids` is empty. Throws JobError
// naming `--device` and the ids that exist when an id is unknown, Error when there is none.
std::vector<Device> openDevices(Span<const std::string> ids = {});

// Replaces every CPU device of at least `units` compute units by sub-devices of `units` each
// (clCreateSubDevices, partitioned equally; as many as fit), each with its own context and
// queue: "0:0" becomes "0:0.0", "0:0.1", ... Several small devices render frames side by side
// (the scheduler's share of a CPU), and units left over stay free for the writer threads.
// Other devices are kept whole. Throws Error when the driver cannot partition.
std::vector<Device> splitCpuDevices(const std::vector<Device>& devices, unsigned units);

}  // namespace noisefarm
