// SPDX-License-Identifier: Apache-2.0
// A job's frames as files: io's EXR writer and frame check with the job's format and provenance.
#include "noisefarm/job.h"

namespace noisefarm {

OutOfRange writeExr(const std::filesystem::path& path, const FrameBuffer& image, const Job& job,
                    std::int64_t frame) {
  const OutputSettings& output = job.output;
  return writeExr(
      path, image,
      {.pixel = output.pixel,
       .channels = output.channels,
       .compression = output.compression,
       .zip_level = output.zip_level,
       .fps = output.fps,
       .gradient_axes = job.pattern.root.dimensions()},
      {.strings = {{kJobAttribute, job.canonical}, {kJobHashAttribute, job.hash}}, .frame = frame});
}

FrameCheck checkFrame(const std::filesystem::path& path, const Job& job, std::int64_t frame) {
  return checkFrame(path, job.hash, frame, job.output.width, job.output.height);
}

}  // namespace noisefarm
