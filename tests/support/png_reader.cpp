// SPDX-License-Identifier: Apache-2.0
// Through libpng's simplified API.
#include "support/png_reader.h"

#include <png.h>

namespace noisefarm::test {

Png readPng(const std::filesystem::path& path) {
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&png, path.c_str())) return {};
  png.format = PNG_FORMAT_RGB;
  Png result{static_cast<int>(png.width), static_cast<int>(png.height),
             std::vector<std::uint8_t>(PNG_IMAGE_SIZE(png))};
  if (!png_image_finish_read(&png, nullptr, result.rgb.data(), 0, nullptr)) return {};
  return result;
}

}  // namespace noisefarm::test
