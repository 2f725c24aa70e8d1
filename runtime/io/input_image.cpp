// SPDX-License-Identifier: Apache-2.0
// Reading input images: PNG through libpng's transforms (every colour type and bit depth to
// 16-bit RGBA; the exact sRGB curve undone here, as the simplified API approximates it with a
// 2.2 power), OpenEXR through readExr (OpenEXR's RGBA interface: Y, RGB and RGBA files alike).
#include "noisefarm/input_image.h"

#include <fmt/format.h>
#include <png.h>
#include <unistd.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <memory>

#include "core/bounded_read.h"
#include "noisefarm/error.h"
#include "noisefarm/output.h"

namespace noisefarm {
namespace {

// The channel of a linear premultiplied RGBA pixel.
float channelOf(const std::array<float, 4>& rgba, ImageChannel channel) {
  switch (channel) {
    case ImageChannel::kRed:
      return rgba[0];
    case ImageChannel::kGreen:
      return rgba[1];
    case ImageChannel::kBlue:
      return rgba[2];
    case ImageChannel::kAlpha:
      return rgba[3];
    case ImageChannel::kLuminance:
      break;
  }
  return 0.2126f * rgba[0] + 0.7152f * rgba[1] + 0.0722f * rgba[2];
}

void checkSize(std::int64_t width, std::int64_t height, std::int64_t max_pixels,
               const std::filesystem::path& file, const KeyPlace& place, const std::string& key) {
  if (width * height > max_pixels) {
    throw place.error(key,
                      fmt::format("'{}' is {} x {}: more than the {} pixels an input image may "
                                  "have; raise the limit with --max-pixels N",
                                  file.string(), width, height, max_pixels));
  }
}

// The 16-bit straight-alpha RGBA codes of a PNG and its transfer function. libpng reports
// errors by longjmp: nothing with a destructor is created between setjmp and the reads.
struct PngCodes {
  png_uint_32 width = 0, height = 0;
  std::vector<std::uint16_t> rgba;
  double file_gamma = 0;  // the gAMA chunk's; 0: sRGB (an sRGB chunk, or no information)
};

void onPngError(png_structp png, png_const_charp message) {
  *static_cast<std::string*>(png_get_error_ptr(png)) = message;
  png_longjmp(png, 1);
}

void onPngWarning(png_structp, png_const_charp) {}

bool readPngCodes(std::FILE* stream, std::uint64_t file_bytes, std::int64_t max_pixels,
                  PngCodes& codes, std::vector<png_bytep>& rows, std::string& error) {
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &error, onPngError, onPngWarning);
  png_infop info = png != nullptr ? png_create_info_struct(png) : nullptr;
  if (info == nullptr) {
    png_destroy_read_struct(&png, nullptr, nullptr);
    error = "out of memory";
    return false;
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    return false;
  }
  png_init_io(png, stream);
  png_read_info(png, info);
  codes.width = png_get_image_width(png, info);
  codes.height = png_get_image_height(png, info);
  if (std::int64_t{codes.width} * codes.height > max_pixels) {
    png_destroy_read_struct(&png, &info, nullptr);
    return true;  // the caller reports the size
  }
  // Deflate packs at most 1032 bytes into one: a header claiming more rows than its file could
  // hold is refused before they are allocated (a 200 KB file could otherwise cost gigabytes).
  const std::uint64_t raw_bytes = std::uint64_t{png_get_rowbytes(png, info) + 1} * codes.height;
  if (raw_bytes > 1032 * file_bytes + 65536) {
    png_destroy_read_struct(&png, &info, nullptr);
    error = fmt::format("its header claims {}x{} pixels, more than its {} bytes can hold",
                        codes.width, codes.height, file_bytes);
    return false;
  }
  int intent = 0;
  double gamma = 0;
  if (png_get_sRGB(png, info, &intent) == 0 && png_get_gAMA(png, info, &gamma) != 0) {
    codes.file_gamma = gamma;
  }
  png_set_expand(png);  // palettes, low bit depths and tRNS to RGB(A) of 8 or 16 bits
  png_set_expand_16(png);
  png_set_gray_to_rgb(png);
  png_set_add_alpha(png, 0xffff, PNG_FILLER_AFTER);
  png_set_swap(png);  // PNG is big-endian; these are host uint16s
  png_set_interlace_handling(png);
  png_read_update_info(png, info);
  codes.rgba.resize(std::size_t{codes.width} * codes.height * 4);
  rows.resize(codes.height);
  for (png_uint_32 y = 0; y < codes.height; ++y) {
    // cppcheck-suppress constStatement ; libpng's png_bytep, whose header cppcheck is not given
    rows[y] = reinterpret_cast<png_bytep>(codes.rgba.data() + std::size_t{y} * codes.width * 4);
  }
  png_read_image(png, rows.data());
  png_destroy_read_struct(&png, &info, nullptr);
  return true;
}

// A PNG code in [0, 1] in linear light.
double pngToLinear(double code, double file_gamma) {
  if (file_gamma > 0) return std::pow(code, 1.0 / file_gamma);
  return code <= 0.04045 ? code / 12.92 : std::pow((code + 0.055) / 1.055, 2.4);
}

InputImage readPng(const std::filesystem::path& file, ImageChannel channel, std::int64_t max_pixels,
                   const KeyPlace& place, const std::string& key) {
  const detail::RegularFile regular(file);
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> stream(
      regular.ok() ? ::fdopen(::dup(regular.fd()), "rb") : nullptr, std::fclose);
  PngCodes codes;
  std::vector<png_bytep> rows;
  std::string error;
  if (stream == nullptr ||
      !readPngCodes(stream.get(), regular.size(), max_pixels, codes, rows, error)) {
    throw place.error(key, fmt::format("cannot read '{}' as PNG: {}", file.string(),
                                       stream == nullptr ? regular.problem() : error));
  }
  checkSize(codes.width, codes.height, max_pixels, file, place, key);
  InputImage image;
  image.width = static_cast<int>(codes.width);
  image.height = static_cast<int>(codes.height);
  image.texels.resize(std::size_t{codes.width} * codes.height);
  // Linear colour, premultiplied as noisefarm's EXRs are; alpha is linear already.
  std::vector<float> linear(65536);
  for (std::size_t code = 0; code < linear.size(); ++code) {
    linear[code] =
        static_cast<float>(pngToLinear(static_cast<double>(code) / 65535.0, codes.file_gamma));
  }
  for (std::size_t i = 0; i < image.texels.size(); ++i) {
    const float alpha = static_cast<float>(codes.rgba[i * 4 + 3]) / 65535.0f;
    image.texels[i] =
        channelOf({linear[codes.rgba[i * 4]] * alpha, linear[codes.rgba[i * 4 + 1]] * alpha,
                   linear[codes.rgba[i * 4 + 2]] * alpha, alpha},
                  channel);
  }
  return image;
}

InputImage readExr(const std::filesystem::path& file, ImageChannel channel, std::int64_t max_pixels,
                   const KeyPlace& place, const std::string& key) {
  FrameBuffer rgba;
  try {
    rgba = noisefarm::readExr(file, max_pixels);
  } catch (const Error& error) {
    throw place.error(key, error.what());
  }
  InputImage image;
  image.width = rgba.width;
  image.height = rgba.height;
  image.texels.reserve(static_cast<std::size_t>(rgba.width) * rgba.height);
  for (int y = 0; y < rgba.height; ++y) {
    for (int x = 0; x < rgba.width; ++x) {
      const float* p = rgba.pixel(x, y);
      image.texels.push_back(channelOf({p[0], p[1], p[2], p[3]}, channel));
    }
  }
  return image;
}

}  // namespace

const std::vector<std::string>& imageChannelNames() {
  static const std::vector<std::string> kNames = {"luminance", "red", "green", "blue", "alpha"};
  return kNames;
}

InputImage readInputImage(const std::filesystem::path& file, ImageChannel channel,
                          std::int64_t max_pixels, const KeyPlace& place, const std::string& key) {
  std::string extension = file.extension().string();
  for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  std::error_code error;
  if (!std::filesystem::is_regular_file(file, error)) {
    // A folder, a FIFO or a device is refused too: reading one could block or never end.
    throw place.error(key, std::filesystem::exists(file, error)
                               ? fmt::format("'{}' is not a regular file", file.string())
                               : fmt::format("no such file: '{}'", file.string()));
  }
  InputImage image;
  if (extension == ".png") {
    image = readPng(file, channel, max_pixels, place, key);
  } else if (extension == ".exr") {
    image = readExr(file, channel, max_pixels, place, key);
  } else {
    throw place.error(key,
                      fmt::format("'{}' is neither .png nor .exr: input images are PNG or OpenEXR",
                                  file.string()));
  }
  image.path = file.string();
  return image;
}

}  // namespace noisefarm
