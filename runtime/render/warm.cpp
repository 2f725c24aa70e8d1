// SPDX-License-Identifier: Apache-2.0
// warmJob: a job's first frame rendered nowhere, and every cache that saves its compiles filled.
#include <chrono>

#include "cl/device_impl.h"
#include "cl/program_cache.h"
#include "noisefarm/renderer.h"

namespace noisefarm {

double warmJob(const Device& device, const Job& job) {
  const auto started = std::chrono::steady_clock::now();
  const detail::CacheLock turn;
  FrameRenderer(device, job).render(job.output.frames.frames().front());
  device.impl().keepBuiltPrograms();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
}

}  // namespace noisefarm
