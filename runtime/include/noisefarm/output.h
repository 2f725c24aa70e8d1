// Writing frames: OpenEXR through the general interface, 8-bit sRGB PNG previews and CSV values,
// each to a temporary file in the destination folder renamed into place, so a crash never
// leaves a truncated frame under its final name.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

#include "noisefarm/image.h"
#include "noisefarm/job.h"

namespace noisefarm {

// Writes `image` as frame `frame` of `job`: its pixel type, channels, compression, frame rate,
// and the job's canonical text and hash as header attributes. Throws IoError.
void writeExr(const std::filesystem::path& path, const Image& image, const Job& job,
              std::int64_t frame);

// Writes an 8-bit sRGB PNG of `image` composited over black, after `exposure` stops, clipped.
void writePng(const std::filesystem::path& path, const Image& image, double exposure);

// Writes the values of `image` (rendered with RenderOptions::values) as text: "x,value" lines
// for a one-row frame, else one line of comma-separated values per row. Throws IoError.
void writeCsv(const std::filesystem::path& path, const Image& image);

// The names of the EXR header attributes noisefarm adds.
inline constexpr const char* kJobAttribute = "noisefarm/job";
inline constexpr const char* kJobHashAttribute = "noisefarm/jobHash";
inline constexpr const char* kFrameAttribute = "noisefarm/frame";

}  // namespace noisefarm
