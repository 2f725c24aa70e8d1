// SPDX-License-Identifier: Apache-2.0
// A job's frames as files: io's EXR writer and frame check with the job's format, colour space
// and provenance.
#include "noisefarm/job.h"

#include "io/color_management.h"

namespace noisefarm {

OutOfRange writeExr(const std::filesystem::path& path, const FrameBuffer& image, const Job& job,
                    std::int64_t frame) {
  const OutputSettings& output = job.output;
  ExrFormat format{.pixel = output.pixel,
                   .channels = output.channels,
                   .compression = output.compression,
                   .zip_level = output.zip_level,
                   .fps = output.fps,
                   .gradient_axes = job.pattern.root.dimensions()};
  ExrProvenance provenance{
      .strings = {{kJobAttribute, job.canonical}, {kJobHashAttribute, job.hash}}, .frame = frame};
  if (output.colorspace.empty()) return writeExr(path, image, format, provenance);
  // The colours converted on a copy: the rendered frame also makes the previews. The colour
  // space's name as OpenImageIO's attribute for it, which Nuke, Houdini and oiiotool read.
  FrameBuffer converted = image;
  detail::convertToColorSpace(converted, output.colorspace);
  format.chromaticities = detail::chromaticitiesOf(output.colorspace);
  provenance.strings.emplace_back("oiio:ColorSpace", output.colorspace);
  return writeExr(path, converted, format, provenance);
}

FrameCheck checkFrame(const std::filesystem::path& path, const Job& job, std::int64_t frame) {
  return checkFrame(path, job.hash, frame, job.output.width, job.output.height);
}

}  // namespace noisefarm
