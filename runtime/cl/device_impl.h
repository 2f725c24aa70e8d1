// What an opened Device holds: the OpenCL objects and the programs built for it.
#pragma once

#include <cstdint>
#include <map>
#include <mutex>
#include <string>

#include "cl/cl.h"
#include "noisefarm/device.h"

namespace noisefarm {

struct Device::Impl {
  DeviceInfo info;
  cl::Device device;
  cl::Context context;
  cl::CommandQueue queue;

  // Builds `source` with `options` once per device and process; throws BuildError with the log.
  cl::Program program(const std::string& source, const std::string& options);

  // Throws Error naming the device's limit when a buffer of `bytes` for `what` of a width x
  // height frame is more than one allocation may have.
  void checkAllocation(std::size_t bytes, const std::string& what, int width, int height) const;

 private:
  std::mutex programs_mutex_;
  std::map<std::uint64_t, cl::Program> programs_;
};

}  // namespace noisefarm
