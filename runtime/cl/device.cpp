// SPDX-License-Identifier: Apache-2.0
// Device discovery over every OpenCL platform, device selection, and the per-device program cache.
#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include <cstdlib>

#include <algorithm>
#include <memory>
#include <optional>
#include <string_view>

#include "cl/device_impl.h"
#include "cl/fault_injection.h"
#include "cl/program_cache.h"
#include "core/hash.h"
#include "noisefarm/error.h"

namespace noisefarm {
namespace {

std::string typeName(cl_device_type type) {
  if (type & CL_DEVICE_TYPE_GPU) return "gpu";
  if (type & CL_DEVICE_TYPE_CPU) return "cpu";
  if (type & CL_DEVICE_TYPE_ACCELERATOR) return "accelerator";
  return "other";
}

void lowerFromEnvironment(std::uint64_t& bytes, const char* variable) {
  if (const char* limit = std::getenv(variable)) {
    const std::uint64_t mib = std::strtoull(limit, nullptr, 10);
    if (mib > 0) bytes = std::min<std::uint64_t>(bytes, mib << 20);
  }
}

// The largest of the widths the kernels are written for (1, 2, 4, 8, 16) not above `preferred`.
int laneCount(cl_uint preferred) {
  int lanes = 1;
  while (lanes < 16 && static_cast<cl_uint>(lanes) * 2 <= preferred) lanes *= 2;
  return lanes;
}

// The form of a device's kernels and read-back that $NOISEFARM_DEVICE_FORM gives every device,
// so that a machine without a GPU runs a GPU's: "auto" (or unset), the device's own; "gpu", a
// discrete GPU's (a pixel a work-item, frames read back from device memory into pinned host
// memory); "cpu", a CPU's (16 pixels a work-item). Throws JobError for any other value.
void applyFormFromEnvironment(DeviceInfo& info) {
  const char* value = std::getenv("NOISEFARM_DEVICE_FORM");
  const std::string_view form = value == nullptr ? "auto" : value;
  if (form == "auto" || form.empty()) return;
  if (form == "gpu") {
    info.lanes = 1;
    info.host_unified_memory = false;
  } else if (form == "cpu") {
    info.lanes = 16;
  } else {
    throw JobError("", "NOISEFARM_DEVICE_FORM",
                   fmt::format("must be auto | gpu | cpu, got {:?}", form));
  }
}

struct Found {
  DeviceInfo info;
  cl::Device device;
};

std::vector<Found> discover() {
  std::vector<cl::Platform> platforms;
  try {
    cl::Platform::get(&platforms);
  } catch (const cl::Error& error) {
    // The ICD loader reports "no platform" as an error; for us it is an empty machine.
    if (error.err() == CL_PLATFORM_NOT_FOUND_KHR) return {};
    throw;
  }
  std::vector<Found> found;
  for (std::size_t p = 0; p < platforms.size(); ++p) {
    std::vector<cl::Device> devices;
    try {
      platforms[p].getDevices(CL_DEVICE_TYPE_ALL, &devices);
    } catch (const cl::Error&) {
      continue;  // a platform with no usable device (CL_DEVICE_NOT_FOUND)
    }
    const std::string platform_name = platforms[p].getInfo<CL_PLATFORM_NAME>();
    const std::string platform_version = platforms[p].getInfo<CL_PLATFORM_VERSION>();
    for (std::size_t d = 0; d < devices.size(); ++d) {
      const cl::Device& device = devices[d];
      DeviceInfo info;
      info.id = fmt::format("{}:{}", p, d);
      info.platform = platform_name;
      info.platform_version = platform_version;
      info.name = device.getInfo<CL_DEVICE_NAME>();
      info.type = typeName(device.getInfo<CL_DEVICE_TYPE>());
      info.vendor = device.getInfo<CL_DEVICE_VENDOR>();
      info.driver_version = device.getInfo<CL_DRIVER_VERSION>();
      info.opencl_c_version = device.getInfo<CL_DEVICE_OPENCL_C_VERSION>();
      info.compute_units = device.getInfo<CL_DEVICE_MAX_COMPUTE_UNITS>();
      info.global_memory = device.getInfo<CL_DEVICE_GLOBAL_MEM_SIZE>();
      info.max_allocation = device.getInfo<CL_DEVICE_MAX_MEM_ALLOC_SIZE>();
      // $NOISEFARM_MAX_ALLOCATION_MIB and $NOISEFARM_DEVICE_MEMORY_MIB lower the limits, to see
      // how a job fares on a smaller device (and to test it).
      lowerFromEnvironment(info.max_allocation, "NOISEFARM_MAX_ALLOCATION_MIB");
      lowerFromEnvironment(info.global_memory, "NOISEFARM_DEVICE_MEMORY_MIB");
      info.max_work_group_size = device.getInfo<CL_DEVICE_MAX_WORK_GROUP_SIZE>();
      info.host_unified_memory = device.getInfo<CL_DEVICE_HOST_UNIFIED_MEMORY>() == CL_TRUE;
      if (device.getInfo<CL_DEVICE_TYPE>() & CL_DEVICE_TYPE_CPU) {
        info.lanes = laneCount(device.getInfo<CL_DEVICE_PREFERRED_VECTOR_WIDTH_FLOAT>());
      }
      applyFormFromEnvironment(info);
      (void)detail::cacheBytes();  // a bad $NOISEFARM_CACHE_MIB fails here, before any work
      // Some drivers pad names with spaces or NULs.
      for (std::string* text : {&info.platform, &info.platform_version, &info.name, &info.vendor,
                                &info.driver_version, &info.opencl_c_version}) {
        while (!text->empty() && (text->back() == '\0' || text->back() == ' ')) text->pop_back();
      }
      found.push_back({std::move(info), device});
    }
  }
  return found;
}

std::shared_ptr<Device::Impl> open(Found found) {
  return cl_util::checked(fmt::format("opening device {}", found.info.id), [&] {
    auto impl = std::make_shared<Device::Impl>();
    impl->info = std::move(found.info);
    impl->device = found.device;
    impl->context = cl::Context(impl->device);
    impl->queue = cl::CommandQueue(impl->context, impl->device, CL_QUEUE_PROFILING_ENABLE);
    return impl;
  });
}

}  // namespace

const DeviceInfo& Device::info() const { return impl_->info; }

std::string devicesJson(Span<const DeviceInfo> devices) {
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
                    {"host_unified_memory", d.host_unified_memory},
                    {"lanes", d.lanes}});
  }
  return list.dump(2);
}

std::vector<DeviceInfo> listDevices() {
  return cl_util::checked("listing OpenCL devices", [] {
    std::vector<DeviceInfo> infos;
    for (Found& found : discover()) infos.push_back(std::move(found.info));
    return infos;
  });
}

std::vector<Device> openDevices(Span<const std::string> ids) {
  std::vector<Found> found = cl_util::checked("listing OpenCL devices", discover);
  if (found.empty()) {
    throw Error(
        "no OpenCL device found: install an OpenCL driver (scripts/setup.sh installs PoCL, "
        "pocl-opencl-icd) and check with `clinfo -l`",
        ExitCode::kRenderFailure);
  }
  std::vector<Device> devices;
  if (ids.empty()) {
    for (Found& f : found) devices.emplace_back(open(std::move(f)));
    return devices;
  }
  for (const std::string& id : ids) {
    auto it =
        std::find_if(found.begin(), found.end(), [&](const Found& f) { return f.info.id == id; });
    if (it == found.end()) {
      std::string known;
      for (const Found& f : found) known += (known.empty() ? "" : " | ") + f.info.id;
      throw JobError("", "--device",
                     fmt::format("no device '{}': the devices are {} (see "
                                 "`noisefarm devices`)",
                                 id, known));
    }
    bool duplicate = std::any_of(devices.begin(), devices.end(),
                                 [&](const Device& d) { return d.info().id == id; });
    if (!duplicate) devices.emplace_back(open(*it));
  }
  return devices;
}

std::vector<Device> splitCpuDevices(const std::vector<Device>& devices, unsigned units) {
  std::vector<Device> result;
  for (const Device& whole : devices) {
    Device::Impl& impl = whole.impl();
    if (impl.info.type != "cpu" || impl.info.compute_units < units || units == 0) {
      result.push_back(whole);
      continue;
    }
    cl_util::checked(
        fmt::format("partitioning device {} into {}-unit sub-devices", impl.info.id, units), [&] {
          const cl_device_partition_property properties[] = {
              CL_DEVICE_PARTITION_EQUALLY, static_cast<cl_device_partition_property>(units), 0};
          std::vector<cl::Device> parts;
          impl.device.createSubDevices(properties, &parts);
          for (std::size_t k = 0; k < parts.size(); ++k) {
            Found found{impl.info, parts[k]};
            found.info.id = fmt::format("{}.{}", impl.info.id, k);
            found.info.compute_units = units;
            result.emplace_back(open(std::move(found)));
          }
        });
  }
  return result;
}

void Device::Impl::checkAllocation(std::size_t bytes, const std::string& what, int width,
                                   int height) const {
  if (bytes <= info.max_allocation) return;
  throw Error(fmt::format("a {}x{} frame needs {} MiB for {}, more than device {} allocates at "
                          "once ({} MiB); lower output.width or output.height",
                          width, height, (bytes + (1 << 20) - 1) >> 20, what, info.id,
                          info.max_allocation >> 20),
              ExitCode::kRenderFailure);
}

cl::Buffer Device::Impl::buffer(cl_mem_flags flags, std::size_t bytes, const std::string& what,
                                void* host) {
  detail::injectFault(info.id, detail::FaultSite::kAllocate);
  if ((flags & CL_MEM_ALLOC_HOST_PTR) != 0) return cl::Buffer(context, flags, bytes, host);
  const std::uint64_t before = buffer_bytes_->fetch_add(bytes);
  if (before + bytes > info.global_memory) {
    buffer_bytes_->fetch_sub(bytes);
    throw Error(
        fmt::format("device {} has {} MiB of memory and this job's buffers there would "
                    "take {} MiB ({} MiB for {}): render in bands (--max-tile PIXELS, "
                    "for noises that band), smaller frames (output.width, "
                    "output.height) or on another device (--device)",
                    info.id, info.global_memory >> 20, (before + bytes + (1 << 20) - 1) >> 20,
                    (bytes + (1 << 20) - 1) >> 20, what),
        ExitCode::kRenderFailure);
  }
  cl::Buffer made;
  try {
    made = cl::Buffer(context, flags, bytes, host);
  } catch (...) {
    buffer_bytes_->fetch_sub(bytes);
    throw;
  }
  // The count drops when OpenCL frees the buffer, whoever held the last reference.
  struct Release {
    std::shared_ptr<std::atomic<std::uint64_t>> counter;
    std::size_t bytes;
  };
  auto release = std::make_unique<Release>(Release{buffer_bytes_, bytes});
  const cl_int status = clSetMemObjectDestructorCallback(
      made(),
      [](cl_mem, void* data) {
        const std::unique_ptr<Release> owned(static_cast<Release*>(data));
        owned->counter->fetch_sub(owned->bytes);
      },
      release.get());
  if (status == CL_SUCCESS) {
    static_cast<void>(release.release());  // the callback owns it now
  } else {
    buffer_bytes_->fetch_sub(bytes);  // uncounted from now on, rather than counted forever
  }
  return made;
}

namespace {

// Asking a driver for a program's binary makes it compile every kernel for any work-group size
// (PoCL: seconds for a large pattern): done only for programs worth keeping.
void storeBinary(const std::string& context, const std::string& disk_key,
                 const cl::Program& program) {
  const std::vector<std::vector<unsigned char>> binaries =
      cl_util::checked(context, [&] { return program.getInfo<CL_PROGRAM_BINARIES>(); });
  if (!binaries.empty()) detail::storeProgramBinary(disk_key, binaries.front());
}

}  // namespace

cl::Program Device::Impl::program(const std::string& source, const std::string& options) {
  const std::uint64_t key = detail::fnv1a64(options, detail::fnv1a64(source));
  std::lock_guard lock(programs_mutex_);
  if (auto it = programs_.find(key); it != programs_.end()) return it->second;
  // On disk the key also names the device and its driver, whose binaries only they read; whole,
  // so that an entry is checked against all of it.
  const std::string disk_key =
      fmt::format("source {:016x}\noptions {}\nplatform {}\ndevice {}\ndriver {}\n{}\n",
                  detail::fnv1a64(source), options, info.platform, info.name, info.driver_version,
                  info.opencl_c_version);
  const std::string context_text =
      fmt::format("building the OpenCL program for device {}", info.id);
  auto build = [&](cl::Program program) {
    try {
      if (detail::faultFor(info.id).fail_at == detail::FaultSite::kBuild) {
        throw BuildError(fmt::format("{} ({})", info.id, info.name), options,
                         "error: the device rejects the program (injected: NOISEFARM_FAULT)");
      }
      program.build(std::vector<cl::Device>{device}, options.c_str());
    } catch (const cl::BuildError& error) {
      std::string log;
      for (const auto& [_, text] : error.getBuildLog()) log += text;
      throw BuildError(fmt::format("{} ({})", info.id, info.name), options, log);
    }
    return program;
  };
  std::optional<cl::Program> built;
  if (std::optional<std::vector<unsigned char>> binary = detail::loadProgramBinary(disk_key)) {
    try {
      built = build(cl::Program(context, {device}, cl::Program::Binaries{std::move(*binary)}));
    } catch (const cl::Error&) {
      // A binary this driver no longer takes, or no longer builds (BuildError, below): built
      // from the source instead, and replaced.
    } catch (const BuildError&) {
    }
  }
  if (!built) {
    built = cl_util::checked(context_text, [&] { return build(cl::Program(context, source)); });
    if (detail::programBuiltBefore(disk_key)) {
      storeBinary(context_text, disk_key, *built);
    } else if (detail::programCacheOn()) {
      unstored_.emplace_back(disk_key, *built);
    }
  }
  programs_.emplace(key, *built);
  return *built;
}

void Device::Impl::keepBuiltPrograms() {
  std::lock_guard lock(programs_mutex_);
  const std::string what = fmt::format("storing the programs built for device {}", info.id);
  for (const auto& [disk_key, program] : unstored_) storeBinary(what, disk_key, program);
  unstored_.clear();
}

}  // namespace noisefarm
