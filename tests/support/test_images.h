// SPDX-License-Identifier: Apache-2.0
// Input images for tests, written with libpng directly (not through noisefarm's writers).
#pragma once

#include <png.h>

#include <cstdint>
#include <filesystem>
#include <vector>

namespace noisefarm::test {

// Writes 8-bit `bytes` of `format` (PNG_FORMAT_GRAY, PNG_FORMAT_GA, ...) as a PNG; false on
// failure.
inline bool writeTestPng(const std::filesystem::path& path, int width, int height,
                         std::uint32_t format, const std::vector<std::uint8_t>& bytes) {
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  png.width = static_cast<png_uint_32>(width);
  png.height = static_cast<png_uint_32>(height);
  png.format = format;
  return png_image_write_to_file(&png, path.c_str(), 0, bytes.data(), 0, nullptr) != 0;
}

}  // namespace noisefarm::test
