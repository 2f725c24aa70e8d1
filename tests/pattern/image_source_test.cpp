// SPDX-License-Identifier: Apache-2.0
// Input images as pattern nodes: texel for texel when a pixel is a texel, bilinear with the
// three edge rules against a double-precision reference, PNG's transfer function undone, the
// gradient, relative paths, and errors naming the key.
#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfOutputFile.h>
#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <string>
#include <vector>

#include "noisefarm/job.h"
#include "noisefarm/renderer.h"
#include "support/cli_runner.h"
#include "support/test_device.h"
#include "support/test_images.h"

using namespace noisefarm;
using Catch::Matchers::Contains;

namespace {

constexpr int kWidth = 16, kHeight = 8;

// Texel (x, y) of the test image: multiples of 1/32, exact in half and float.
double texel(int x, int y) { return ((x * 7 + y * 13) % 33) / 32.0; }

// Writes the test image as an OpenEXR file with float R, G, B channels (G and B: 1 - R).
void writeTestExr(const std::filesystem::path& file) {
  Imf::Header header(kWidth, kHeight);
  for (const char* name : {"R", "G", "B"}) header.channels().insert(name, Imf::Channel(Imf::FLOAT));
  std::vector<float> red, rest;
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      red.push_back(static_cast<float>(texel(x, y)));
      rest.push_back(static_cast<float>(1.0 - texel(x, y)));
    }
  }
  Imf::FrameBuffer buffer;
  const std::size_t row = kWidth * sizeof(float);
  buffer.insert("R", Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(red.data()), 4, row));
  buffer.insert("G", Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(rest.data()), 4, row));
  buffer.insert("B", Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(rest.data()), 4, row));
  Imf::OutputFile out(file.c_str(), header);
  out.setFrameBuffer(buffer);
  out.writePixels(kHeight);
}

// One texel index of an axis of n under an edge rule, as the formulas define it.
int edgeIndex(int i, int n, const std::string& edge) {
  if (edge == "clamp") return std::clamp(i, 0, n - 1);
  if (edge == "repeat") return ((i % n) + n) % n;
  const int m = ((i % (2 * n)) + 2 * n) % (2 * n);
  return m < n ? m : 2 * n - 1 - m;
}

// The image of size (sx, sy) centred on (cx, cy) at noise-space (x, y), bilinear.
double bilinear(double x, double y, double sx, double sy, double cx, double cy,
                const std::string& edge) {
  const double u = (x - (cx - sx / 2)) * kWidth / sx - 0.5;
  const double v = ((cy + sy / 2) - y) * kHeight / sy - 0.5;
  const double i = std::floor(u), j = std::floor(v);
  const double fu = u - i, fv = v - j;
  auto at = [&](double a, double b) {
    return texel(edgeIndex(static_cast<int>(a), kWidth, edge),
                 edgeIndex(static_cast<int>(b), kHeight, edge));
  };
  return (1 - fv) * ((1 - fu) * at(i, j) + fu * at(i + 1, j)) +
         fv * ((1 - fu) * at(i, j + 1) + fu * at(i + 1, j + 1));
}

double srgbToLinear(double code) {
  const double c = code / 255.0;
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

}  // namespace

TEST_CASE("an image whose texels are the frame's pixels renders texel for texel", "[pattern]") {
  test::TempDir dir;
  const std::filesystem::path file = dir.path() / "test.exr";
  writeTestExr(file);
  // 16 noise-space units across 16 pixels: every pixel centre is a texel centre.
  const std::vector<std::string> image = {"pattern.frequency=16", "pattern.channel=red",
                                          "pattern.path=\"" + file.string() + "\""};
  std::vector<std::string> plain = image;
  plain.push_back("pattern.type=image");
  const std::vector<float> values = test::renderValues(kWidth, kHeight, plain);
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      REQUIRE(values[static_cast<std::size_t>(y) * kWidth + x] == texel(x, y));
    }
  }
  // Warping it by zero strength returns it exactly.
  const std::vector<float> warped =
      test::renderValues(kWidth, kHeight,
                         {"pattern.type=warp", "pattern.strength=[0, 0]", "pattern.frequency=16",
                          "pattern.source.type=image", "pattern.source.channel=red",
                          "pattern.source.path=\"" + file.string() + "\""});
  CHECK(warped == values);
  // Luminance is Rec. 709's weights of linear R, G, B.
  plain.back() = "pattern.channel=luminance";
  plain.push_back("pattern.type=image");
  const std::vector<float> luminance = test::renderValues(kWidth, kHeight, plain);
  CHECK(luminance[5] == Approx(0.2126 * texel(5, 0) + 0.7874 * (1 - texel(5, 0))).margin(1e-6));
}

TEST_CASE("images are bilinear between texel centres and clamp, repeat or mirror beyond",
          "[pattern]") {
  test::TempDir dir;
  const std::filesystem::path file = dir.path() / "test.exr";
  writeTestExr(file);
  const std::vector<double> points = test::randomPoints(4000, 3, -9, 9);
  for (const std::string edge : {"clamp", "repeat", "mirror"}) {
    INFO(edge);
    const PatternNode node = test::patternOf(
        {"pattern.type=image", "pattern.channel=red", "pattern.path=\"" + file.string() + "\"",
         "pattern.edge=" + edge, "pattern.size=[4, 1.5]", "pattern.center=[0.5, -0.25]"});
    std::vector<float> gradients;
    const std::vector<float> values = samplePattern(test::testDevice(), node, points, &gradients);
    for (std::size_t i = 0; i < values.size(); ++i) {
      const double x = points[i * 3], y = points[i * 3 + 1];
      REQUIRE(values[i] == Approx(bilinear(x, y, 4, 1.5, 0.5, -0.25, edge)).margin(2e-5));
    }
    // Bilinear patches are smooth inside; central differences straddle their seams sometimes.
    CHECK(test::gradientAgreement(node, points, 1e-4, 1e-2) > 0.97);
  }
}

TEST_CASE("PNG images are read in linear light, colour premultiplied by alpha", "[pattern]") {
  test::TempDir dir;
  const std::filesystem::path file = dir.path() / "grey.png";
  // Grey and alpha codes across a row.
  std::vector<std::uint8_t> codes;
  for (int x = 0; x < 32; ++x) {
    codes.push_back(static_cast<std::uint8_t>(x * 8));
    codes.push_back(static_cast<std::uint8_t>(255 - x * 4));
  }
  REQUIRE(test::writeTestPng(file, 32, 1, PNG_FORMAT_GA, codes));
  const std::vector<double> points = {-1.0 + 1.0 / 32, 0, 0, 0.5 + 1.0 / 32, 0, 0};
  for (const std::string channel : {"alpha", "luminance"}) {
    const PatternNode node =
        test::patternOf({"pattern.type=image", "pattern.path=\"" + file.string() + "\"",
                         "pattern.channel=" + channel, "pattern.size=[2, 1]"});
    const std::vector<float> values = samplePattern(test::testDevice(), node, points);
    for (int k = 0; k < 2; ++k) {
      const int x = k == 0 ? 0 : 24;  // the texels the points are the centres of
      const double alpha = codes[x * 2 + 1] / 255.0;
      const double expected = channel == "alpha" ? alpha : srgbToLinear(codes[x * 2]) * alpha;
      CHECK(values[k] == Approx(expected).margin(1e-4));
    }
  }
}

TEST_CASE("image paths are relative to the job file's folder", "[pattern][job]") {
  test::TempDir dir;
  std::filesystem::create_directory(dir.path() / "jobs");
  writeTestExr(dir.path() / "jobs" / "test.exr");
  std::ofstream(dir.path() / "jobs" / "job.toml") << "[pattern]\ntype = \"warp\"\n"
                                                     "[pattern.source]\ntype = \"image\"\n"
                                                     "path = \"test.exr\"\n";
  const Job job = loadJob(dir.path() / "jobs" / "job.toml");
  const ImageSpec& image = job.pattern.root.children.front().image;
  CHECK(image.data->width == kWidth);
  // No size: the frame's width (the pattern's frequency) and the image's aspect.
  CHECK(image.size[0] == job.pattern.frequency);
  CHECK(image.size[1] == job.pattern.frequency * kHeight / kWidth);
}

TEST_CASE("an input image's pixels are part of the job's hash", "[pattern][job]") {
  test::TempDir dir;
  const auto hashWith = [&](const std::string& name, std::uint8_t code) {
    REQUIRE(test::writeTestPng(dir.path() / name, 2, 1, PNG_FORMAT_GRAY, {code, 7}));
    std::ofstream(dir.path() / "job.toml")
        << "[pattern]\ntype = \"image\"\npath = \"" << name << "\"\n";
    return loadJob(dir.path() / "job.toml").hash;
  };
  const std::string first = hashWith("a.png", 10);
  CHECK(hashWith("a.png", 10) == first);
  CHECK(hashWith("a.png", 11) != first);  // edited in place: every frame is stale
}

TEST_CASE("input image errors name the key and the reason", "[pattern][job]") {
  test::TempDir dir;
  const std::string missing = (dir.path() / "missing.png").string();
  std::ofstream(dir.path() / "broken.png") << "not a PNG";
  std::ofstream(dir.path() / "notes.txt") << "text";
  const auto error = test::jobErrorOf;
  CHECK_THAT(error({"pattern.type=warp", "pattern.source.type=image",
                    "pattern.source.path=\"" + missing + "\""}),
             Contains("pattern.source.path") && Contains("no such file"));
  CHECK_THAT(error({"pattern.type=image",
                    "pattern.path=\"" + (dir.path() / "broken.png").string() + "\""}),
             Contains("pattern.path") && Contains("as PNG"));
  CHECK_THAT(
      error({"pattern.type=image", "pattern.path=\"" + (dir.path() / "notes.txt").string() + "\""}),
      Contains("pattern.path") && Contains(".png nor .exr"));
  CHECK_THAT(error({"pattern.type=image"}), Contains("pattern.path") && Contains("missing"));
  // A folder or a device (reading /dev/zero would never end) is no image.
  for (const std::string& path : {dir.path().string() + "/", std::string("/dev/zero")}) {
    CHECK_THAT(error({"pattern.type=image", "pattern.path=\"" + path + "\""}),
               Contains("pattern.path") && Contains("is not a regular file"));
  }
  CHECK_THAT(error({"pattern.type=image", "pattern.path=\"" + missing + "\"", "pattern.edge=wrap"}),
             Contains("pattern.edge") && Contains("mirror"));
}
