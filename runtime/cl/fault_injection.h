// SPDX-License-Identifier: Apache-2.0
// Faults injected for tests through $NOISEFARM_FAULT, so that every failure path of a device can
// be exercised on healthy ones: "ID:KIND=VALUE", several comma-separated, where KIND is
//   fail-after=N   device ID fails (CL_OUT_OF_RESOURCES) on its (N+1)th frame
//   slow=F         device ID renders F times slower (it sleeps F - 1 times each frame's time)
//   fail-at=SITE   device ID's OpenCL call at SITE fails: build (the program is rejected, with
//                  a build log), allocate (a buffer), enqueue (a kernel launch), map (a host
//                  block), read (waiting for a read-back), profile (a frame's timings: the
//                  driver gives no profiling info, which is not a failure)
#pragma once

#include <cstdint>
#include <optional>
#include <string>

namespace noisefarm::detail {

enum class FaultSite { kBuild, kAllocate, kEnqueue, kMap, kRead, kProfile };

struct Fault {
  double slow = 1.0;
  std::int64_t fail_after = -1;  // frames rendered before failing; -1: never
  std::optional<FaultSite> fail_at;
};

// The faults of device `id` (none unless $NOISEFARM_FAULT names it), read once per process.
const Fault& faultFor(const std::string& id);

// Throws the cl::Error the OpenCL call at `site` would, when device `id` is to fail there.
void injectFault(const std::string& id, FaultSite site);

}  // namespace noisefarm::detail
