// SPDX-License-Identifier: Apache-2.0
// renderSequence: a job's frames on devices, each through its FrameRenderer (with the faults
// a test asks for), and the host memory that takes.
#include "noisefarm/renderer.h"
#include "noisefarm/sequence.h"
#include "schedule/faulty_source.h"

namespace noisefarm {

SequenceStats renderSequence(Span<const Device> devices, const Job& job,
                             Span<const std::int64_t> frames, const SequenceOptions& options) {
  std::vector<SequenceDevice> sources;
  for (const Device& device : devices) {
    sources.push_back({device.info().id, [&device, &job, &options] {
                         return detail::withFaults(
                             std::make_unique<FrameRenderer>(device, job, options.render),
                             detail::faultFor(device.info().id));
                       }});
  }
  return renderFrames(sources, frames, options);
}

std::uint64_t sequenceHostBytes(const Job& job, const SequenceOptions& options,
                                std::size_t devices) {
  // Rows are padded to the work-group shape (at most 4 rows, 32 pixels): count them so.
  const std::uint64_t pixels = (std::uint64_t(job.output.width) + 31) / 32 * 32 *
                               ((std::uint64_t(job.output.height) + 3) / 4 * 4);
  const std::uint64_t frame =
      pixels * (16 + (job.output.derivatives ? 16 : 0) + (options.render.values ? 4 : 0));
  // A writer interleaves a frame in the file's pixel type, and compresses from a copy.
  const std::uint64_t channel_bytes = job.output.pixel == PixelType::kHalf ? 2 : 4;
  const std::uint64_t channels = 4 + (job.output.derivatives ? 4 : 0);
  const std::uint64_t encoding = 2 * pixels * channel_bytes * channels;
  const auto writers = static_cast<std::uint64_t>(writerCount(options));
  // Per device two frames in flight and two queued (plus one queued a writer); each writer
  // one frame it writes.
  const std::uint64_t frames = 4 * devices + 2 * writers;
  return frames * frame + writers * encoding;
}

}  // namespace noisefarm
