// SPDX-License-Identifier: Apache-2.0
// 8-bit previews (the tone curve and transfer all previews share, or OpenColorIO's view) and PNGs
// of them through libpng's simplified API, written into an AtomicFile.
#include <png.h>

#include <algorithm>
#include <cmath>

#include "core/atomic_file.h"
#include "io/color_management.h"
#include "noisefarm/error.h"
#include "noisefarm/output.h"

namespace noisefarm {
namespace {

std::uint8_t toCode8(float value, bool srgb) {
  const float c = std::clamp(value, 0.0f, 1.0f);
  const float encoded = !srgb             ? c
                        : c <= 0.0031308f ? 12.92f * c
                                          : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
  return static_cast<std::uint8_t>(std::lround(encoded * 255.0f));
}

// Identity up to the knee, then an exponential shoulder with slope 1 at the knee, reaching 1
// only at infinity.
float shoulder(float c) {
  constexpr float kKnee = 0.8f;
  if (c <= kKnee) return c;
  return kKnee + (1.0f - kKnee) * (1.0f - std::exp(-(c - kKnee) / (1.0f - kKnee)));
}

}  // namespace

std::vector<std::uint8_t> previewRgb(const FrameBuffer& image, const PreviewTone& tone) {
  const auto gain = static_cast<float>(std::exp2(tone.exposure));
  const auto count = static_cast<std::size_t>(image.width) * image.height;
  std::vector<float> exposed(count * 3);
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const float* p = image.pixel(x, y);
      float* out = &exposed[(static_cast<std::size_t>(y) * image.width + x) * 3];
      for (int c = 0; c < 3; ++c) out[c] = p[c] * gain;
    }
  }
  std::vector<std::uint8_t> rgb(count * 3);
  if (!tone.view.empty()) {
    // OpenColorIO's view makes display code values.
    detail::applyView(exposed.data(), count, tone);
    std::transform(exposed.begin(), exposed.end(), rgb.begin(),
                   [](float code) { return toCode8(code, /*srgb=*/false); });
  } else {
    std::transform(exposed.begin(), exposed.end(), rgb.begin(), [&](float value) {
      return toCode8(tone.shoulder ? shoulder(value) : value, tone.srgb);
    });
  }
  return rgb;
}

void writePng(const std::filesystem::path& path, const FrameBuffer& image,
              const PreviewTone& tone) {
  const std::vector<std::uint8_t> rgb = previewRgb(image, tone);
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  png.width = static_cast<png_uint_32>(image.width);
  png.height = static_cast<png_uint_32>(image.height);
  png.format = PNG_FORMAT_RGB;
  png_alloc_size_t size = 0;
  if (!png_image_write_get_memory_size(png, size, 0, rgb.data(), 0, nullptr)) {
    throw IoError(path.string(), png.message);
  }
  std::vector<std::uint8_t> encoded(size);
  if (!png_image_write_to_memory(&png, encoded.data(), &size, 0, rgb.data(), 0, nullptr)) {
    throw IoError(path.string(), png.message);
  }
  detail::AtomicFile file(path);
  file.write(encoded.data(), size);
  file.commit();
}

}  // namespace noisefarm
