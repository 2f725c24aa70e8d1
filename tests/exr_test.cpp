// SPDX-License-Identifier: Apache-2.0
// EXR and PNG output: read back with OpenEXR and libpng, pixels, channels and attributes.
#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfInputFile.h>
#include <ImfIntAttribute.h>
#include <ImfStandardAttributes.h>
#include <ImfStringAttribute.h>
#include <half.h>
#include <png.h>

#include <fmt/format.h>
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "noisefarm/error.h"
#include "noisefarm/job.h"
#include "noisefarm/output.h"
#include "support/cli_runner.h"

using namespace noisefarm;

namespace {

// Smooth rows, then from row `noisy_from` on values no compressor shrinks (from 16: ZIP's
// second chunk, which it then stores as it is).
FrameBuffer testImage(int width, int height, int pitch, int noisy_from = 16) {
  FrameBuffer image{width, height, pitch, HostFloats(static_cast<std::size_t>(pitch) * height * 4)};
  std::uint32_t state = 1;
  auto noisy = [&state] {
    state = state * 1664525u + 1013904223u;
    return static_cast<float>(state >> 8) / (1 << 24) * 2000.0f - 1000.0f;
  };
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < pitch; ++x) {
      float* p = image.rgba.data() + (static_cast<std::size_t>(y) * pitch + x) * 4;
      if (y >= noisy_from) {
        for (int c = 0; c < 4; ++c) p[c] = noisy();
        continue;
      }
      p[0] = 0.01f * x;
      p[1] = 0.02f * y;
      p[2] = 1.5f + 0.001f * (x + y);  // HDR values survive
      p[3] = 0.25f + 0.5f * ((x + y) % 2);
    }
  }
  return image;
}

Job jobWith(const std::string& pixel, const std::string& channels, const std::string& compression) {
  return parseJob("[pattern]\ntype = \"white\"\n", "<test>",
                  std::vector<std::string>{"output.pixel=" + pixel, "output.channels=" + channels,
                                           "output.compression=" + compression, "output.fps=25"});
}

}  // namespace

TEST_CASE("EXR round trip: pixels, channels and attributes", "[exr]") {
  const std::string pixel = GENERATE("half", "float");
  const std::string channels = GENERATE("y", "rgb", "rgba");
  const std::string compression = GENERATE("none", "zip", "zips", "piz", "dwaa");
  const bool gradients = GENERATE(false, true);
  INFO(pixel << " " << channels << " " << compression << (gradients ? " gradients" : ""));
  test::TempDir dir;
  FrameBuffer image = testImage(37, 23, 40);
  if (gradients) {
    image.gradients.resize(image.rgba.size());
    for (std::size_t i = 0; i < image.gradients.size(); ++i) {
      image.gradients.data()[i] = 0.5f * static_cast<float>(i % 97) - 3.0f;
    }
  }
  const Job job = jobWith(pixel, channels, compression);
  const int axes = gradients ? job.pattern.root.dimensions() : 0;
  const auto path = dir.path() / "frame.0003.exr";
  writeExr(path, image, job, 3);
  CHECK(dir.files() == std::vector<std::string>{"frame.0003.exr"});  // no temporary left

  Imf::InputFile file(path.c_str());
  const Imf::Header& header = file.header();
  const Imath::Box2i window = header.dataWindow();
  CHECK(window.min == Imath::V2i(0, 0));
  CHECK(window.max == Imath::V2i(36, 22));
  CHECK(header.displayWindow() == window);
  REQUIRE(Imf::hasFramesPerSecond(header));
  CHECK(Imf::framesPerSecond(header) == Imf::Rational(25, 1));
  // The colour space said in the file: Rec. 709 / sRGB primaries, D65 white.
  REQUIRE(Imf::hasChromaticities(header));
  const Imf::Chromaticities& primaries = Imf::chromaticities(header);
  CHECK(primaries.red == Imath::V2f(0.64f, 0.33f));
  CHECK(primaries.green == Imath::V2f(0.30f, 0.60f));
  CHECK(primaries.blue == Imath::V2f(0.15f, 0.06f));
  CHECK(primaries.white == Imath::V2f(0.3127f, 0.3290f));
  CHECK(Imf::hasCapDate(header));
  const std::string job_text = header.typedAttribute<Imf::StringAttribute>(kJobAttribute).value();
  CHECK(job_text.starts_with(job.canonical));
  CHECK(job_text.find_first_not_of('\n', job.canonical.size()) == std::string::npos);
  CHECK(header.typedAttribute<Imf::StringAttribute>(kJobHashAttribute).value() == job.hash);
  CHECK(header.typedAttribute<Imf::IntAttribute>(kFrameAttribute).value() == 3);
  CHECK_THAT(header.typedAttribute<Imf::StringAttribute>("software").value(),
             Catch::Matchers::StartsWith("noisefarm "));

  std::vector<std::string> names = channels == "y" ? std::vector<std::string>{"Y"}
                                   : channels == "rgb"
                                       ? std::vector<std::string>{"B", "G", "R"}
                                       : std::vector<std::string>{"A", "B", "G", "R"};
  const char* gradient_names[] = {"dx", "dy", "dz", "dw"};
  for (int axis = 0; axis < axes; ++axis) names.emplace_back(gradient_names[axis]);
  std::vector<std::string> found;
  const Imf::PixelType type = pixel == "half" ? Imf::HALF : Imf::FLOAT;
  for (auto it = header.channels().begin(); it != header.channels().end(); ++it) {
    found.push_back(it.name());
    CHECK(it.channel().type == type);
  }
  CHECK(found == names);

  // Read every channel back as float and compare with what was written, rounded to the type.
  const std::size_t count = static_cast<std::size_t>(image.width) * image.height;
  std::map<std::string, std::vector<float>> planes;
  Imf::FrameBuffer frame_buffer;
  for (const std::string& name : names) {
    planes[name].resize(count);
    frame_buffer.insert(name, Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(planes[name].data()),
                                         sizeof(float), sizeof(float) * image.width));
  }
  file.setFrameBuffer(frame_buffer);
  file.readPixels(0, image.height - 1);
  // DWAA is lossy: only its layout is checked.
  if (compression == "dwaa") return;
  auto stored = [&](float value) { return pixel == "half" ? float(half(value)) : value; };
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const float* p = image.pixel(x, y);
      const std::size_t i = static_cast<std::size_t>(y) * image.width + x;
      for (int axis = 0; axis < axes; ++axis) {
        REQUIRE(planes[gradient_names[axis]][i] == stored(image.gradient(x, y)[axis]));
      }
      if (channels == "y") {
        REQUIRE(planes["Y"][i] == stored(0.2126f * p[0] + 0.7152f * p[1] + 0.0722f * p[2]));
        continue;
      }
      REQUIRE(planes["R"][i] == stored(p[0]));
      REQUIRE(planes["G"][i] == stored(p[1]));
      REQUIRE(planes["B"][i] == stored(p[2]));
      if (channels == "rgba") REQUIRE(planes["A"][i] == stored(p[3]));
    }
  }
}

TEST_CASE("output.zip_level trades file size for time, never pixels", "[exr]") {
  test::TempDir dir;
  const FrameBuffer image = testImage(256, 128, 256, 128);
  auto written = [&](int level) {
    const Job job = parseJob("[pattern]\ntype = \"white\"\n", "<test>",
                             std::vector<std::string>{"output.zip_level=" + std::to_string(level)});
    CHECK(job.output.zip_level == level);
    const auto path = dir.path() / ("level" + std::to_string(level) + ".exr");
    writeExr(path, image, job, 1);
    Imf::InputFile file(path.c_str());
    std::vector<float> values(static_cast<std::size_t>(image.width) * image.height * 4);
    Imf::FrameBuffer frame_buffer;
    const char* names[] = {"R", "G", "B", "A"};
    for (std::size_t c = 0; c < 4; ++c) {
      frame_buffer.insert(names[c], Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(&values[c]),
                                               4 * sizeof(float), 4 * sizeof(float) * image.width));
    }
    file.setFrameBuffer(frame_buffer);
    file.readPixels(0, image.height - 1);
    return std::make_pair(values, std::filesystem::file_size(path));
  };
  const auto [fast, fast_bytes] = written(1);
  const auto [small, small_bytes] = written(9);
  CHECK(fast == small);
  CHECK(small_bytes < fast_bytes);
}

TEST_CASE("exrheader reads what noisefarm writes", "[exr]") {
  test::TempDir dir;
  const auto path = dir.path() / "frame.exr";
  writeExr(path, testImage(16, 8, 16), jobWith("half", "rgba", "dwaa"), 1);
  const test::CliResult result = test::runProgram("exrheader", {path.string()});
  REQUIRE(result.exit_code == 0);
  CHECK_THAT(result.out, Catch::Matchers::Contains("compression (type compression): dwa"));
  CHECK_THAT(result.out, Catch::Matchers::Contains("noisefarm/jobHash"));
}

TEST_CASE("ffmpeg reads frames whatever the length of their job's text", "[exr]") {
  // Debian 12's ffmpeg (5.1) loses its place after an attribute longer than 255 bytes unless
  // what follows brings it back, by the length of that attribute modulo 771 (exr_writer.cpp):
  // one frame a length for 771 lengths in a row, set by the output path's, read by one ffmpeg
  // that stops at the first frame it cannot decode.
  test::TempDir dir;
  const FrameBuffer image = testImage(32, 16, 32);
  for (int extra = 0; extra < 771; ++extra) {
    const Job job = parseJob(
        "[pattern]\ntype = \"white\"\n", "<test>",
        std::vector<std::string>{
            "output.path=\"" + std::string(static_cast<std::size_t>(extra), 'x') + ".####.exr\""});
    writeExr(dir.path() / fmt::format("f.{:04}.exr", extra), image, job, 1);
  }
  const test::CliResult ffmpeg =
      test::runProgram("ffmpeg", {"-v", "error", "-xerror", "-start_number", "0", "-i",
                                  (dir.path() / "f.%04d.exr").string(), "-f", "null", "-"});
  INFO(ffmpeg.err);
  CHECK(ffmpeg.exit_code == 0);
  CHECK(ffmpeg.err.empty());
}

TEST_CASE("a failed write leaves no file under the final name", "[exr]") {
  test::TempDir dir;
  const auto path = dir.path() / "missing-folder" / "frame.exr";
  CHECK_THROWS_AS(writeExr(path, testImage(8, 8, 8), jobWith("half", "rgba", "zip"), 1), IoError);
  CHECK(dir.files().empty());
}

TEST_CASE("PNG preview: 8-bit sRGB of the colour over black", "[png]") {
  test::TempDir dir;
  const auto path = dir.path() / "preview.png";
  FrameBuffer image = testImage(10, 4, 12);
  image.rgba[0] = 0.5f;  // pixel (0, 0) red: linear 0.5 is sRGB 188
  writePng(path, image);
  CHECK(dir.files() == std::vector<std::string>{"preview.png"});
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  REQUIRE(png_image_begin_read_from_file(&png, path.c_str()));
  CHECK(png.width == 10);
  CHECK(png.height == 4);
  png.format = PNG_FORMAT_RGB;
  std::vector<std::uint8_t> pixels(PNG_IMAGE_SIZE(png));
  REQUIRE(png_image_finish_read(&png, nullptr, pixels.data(), 0, nullptr));
  CHECK(pixels[0] == 188);
  CHECK(pixels[2] == 255);  // 1.5 clips to white
  // One stop less exposure halves linear light: 0.25 is sRGB 137.
  writePng(path, image, {.exposure = -1.0});
  png_image again{};
  again.version = PNG_IMAGE_VERSION;
  REQUIRE(png_image_begin_read_from_file(&again, path.c_str()));
  again.format = PNG_FORMAT_RGB;
  REQUIRE(png_image_finish_read(&again, nullptr, pixels.data(), 0, nullptr));
  CHECK(pixels[0] == 137);
}

TEST_CASE("an EXR never holds inf or NaN: beyond the pixel type clamped, NaN as 0, counted",
          "[exr]") {
  const float inf = std::numeric_limits<float>::infinity();
  const float nan = std::numeric_limits<float>::quiet_NaN();
  // Colour and gradient values a render can reach: an HDR background of 1e5, a derivative of a
  // steep fBm, an overflow, and a NaN.
  const std::vector<float> values = {1e5f, -7e4f, 65504.0f, inf, -inf, nan, 0.5f, 3e38f};
  FrameBuffer image{2, 1, 2, HostFloats(8)};
  image.gradients = HostFloats(8);
  for (std::size_t i = 0; i < 8; ++i) image.rgba[i] = image.gradients[i] = values[i];
  for (const std::string pixel : {"half", "float"}) {
    for (const std::string compression : {"none", "zip", "piz"}) {
      INFO(pixel << ' ' << compression);
      const test::TempDir dir;
      const std::filesystem::path path = dir.path() / "f.exr";
      Job job = jobWith(pixel, "rgba", compression);
      job.output.derivatives = true;
      const OutOfRange held = writeExr(path, image, job, 1);
      Imf::InputFile file(path.c_str());
      Imf::FrameBuffer frame_buffer;
      std::map<std::string, std::vector<float>> planes;
      for (auto it = file.header().channels().begin(); it != file.header().channels().end(); ++it) {
        planes[it.name()].resize(2);
        frame_buffer.insert(
            it.name(), Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(planes[it.name()].data()),
                                  sizeof(float), sizeof(float) * 2));
      }
      file.setFrameBuffer(frame_buffer);
      file.readPixels(0, 0);
      const float largest = pixel == "half" ? 65504.0f : std::numeric_limits<float>::max();
      const char* order[] = {"R", "G", "B", "A"};
      for (int x = 0; x < 2; ++x) {
        for (int c = 0; c < 4; ++c) {
          const float written = values[std::size_t(x) * 4 + c];
          const float expected = std::isnan(written)            ? 0.0f
                                 : std::fabs(written) > largest ? std::copysign(largest, written)
                                                                : written;
          for (const std::string& channel : {std::string(order[c]), std::string("d") + "xyzw"[c]}) {
            if (!planes.contains(channel)) continue;  // white noise is 3D: no dw
            INFO(channel << " at " << x);
            const float read = planes[channel][std::size_t(x)];
            CHECK(std::isfinite(read));
            CHECK(read == (pixel == "half" ? float(half(expected)) : expected));
          }
        }
      }
      // Beyond: the colour's inf and -inf, and the gradients' -inf (dx, dy, dz of each pixel);
      // in half also 1e5, -7e4 and 3e38 of the colour and 1e5, -7e4 of the gradients.
      CHECK(held.not_a_number == 2);
      CHECK(held.clamped == (pixel == "half" ? 8u : 3u));
    }
  }
}

TEST_CASE("a data preview maps values to codes linearly: 0.5 is 128, not sRGB's 188", "[png]") {
  FrameBuffer image = testImage(3, 1, 4);
  const float values[] = {0.5f, 0.25f, 1.5f};
  for (int x = 0; x < 3; ++x) image.rgba[x * 4] = values[x];
  const std::vector<std::uint8_t> data = previewRgb(image, {.srgb = false});
  CHECK(data[0] == 128);  // round(0.5 * 255)
  CHECK(data[3] == 64);
  CHECK(data[6] == 255);
  CHECK(previewRgb(image, {})[0] == 188);
}

TEST_CASE("the preview shoulder keeps values up to 0.8 and rolls HDR off below white", "[png]") {
  FrameBuffer image = testImage(4, 1, 4);
  const float values[] = {0.5f, 0.8f, 1.5f, 8.0f};
  for (int x = 0; x < 4; ++x) image.rgba[x * 4] = values[x];
  const std::vector<std::uint8_t> clip = previewRgb(image, {});
  const std::vector<std::uint8_t> soft = previewRgb(image, {.shoulder = true});
  CHECK(soft[0] == clip[0]);  // below the knee: untouched
  CHECK(soft[3] == clip[3]);
  // 0.8 + 0.2 (1 - e^-3.5) = 0.9940 is sRGB 254; clipped, 1.5 is white already.
  CHECK(soft[6] == 254);
  CHECK(clip[6] == 255);
  CHECK(soft[9] == 255);  // 8: within rounding of white
  CHECK(soft[0] < soft[3]);
  CHECK(soft[3] < soft[6]);
}
