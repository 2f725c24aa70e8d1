// SPDX-License-Identifier: Apache-2.0
// What an opened Device holds: the OpenCL objects and the programs built for it.
#pragma once

#include <atomic>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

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

  // Stores every program built here from source, and not stored at its build, in noisefarm's
  // program cache now rather than at its second build (`noisefarm warm`): after the frames that
  // made the driver compile their kernels, so that the binary holds those too.
  void keepBuiltPrograms();

  // Throws Error naming the device's limit when a buffer of `bytes` for `what` of a width x
  // height frame is more than one allocation may have.
  void checkAllocation(std::size_t bytes, const std::string& what, int width, int height) const;

  // A buffer of `bytes` for `what`, counted against the device's memory while it lives: one
  // that would take the device's buffers past info.global_memory is refused with an Error
  // naming the limit, rather than failing later as CL_MEM_OBJECT_ALLOCATION_FAILURE (drivers
  // allocate lazily). Host-mapped buffers (CL_MEM_ALLOC_HOST_PTR) live in host memory and do
  // not count. `host` as clCreateBuffer's host_ptr.
  cl::Buffer buffer(cl_mem_flags flags, std::size_t bytes, const std::string& what,
                    void* host = nullptr);

 private:
  std::mutex programs_mutex_;
  std::map<std::uint64_t, cl::Program> programs_;
  std::vector<std::pair<std::string, cl::Program>> unstored_;  // by their program cache keys
  // Shared with the buffers' destructor callbacks, which may run after the device is closed.
  std::shared_ptr<std::atomic<std::uint64_t>> buffer_bytes_ =
      std::make_shared<std::atomic<std::uint64_t>>(0);
};

}  // namespace noisefarm
