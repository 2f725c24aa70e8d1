// SPDX-License-Identifier: Apache-2.0
// Whole-image noises below the root: each a field computed on the frame's pixel lattice and
// sampled by its parent. Texel for texel its root rendering where a pixel is a texel, tiling
// where its frames tile, mirrored where they do not, animated as at the root and inside loops
// exactly, and the compositions the lecture asks for (a warp displaced by averaged noise,
// turbulence over coloured noise, fire from spectral noise) render with detail.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>
#include <vector>

#include "noisefarm/job.h"
#include "noisefarm/renderer.h"
#include "support/test_device.h"

using namespace noisefarm;
using Catch::Matchers::Contains;

namespace {

constexpr int kWidth = 96, kHeight = 64;

std::vector<float> valuesOf(const Job& job, std::int64_t frame) {
  FrameRenderer renderer(test::testDevice(), job, {.values = true});
  const FrameBuffer image = renderer.render(frame);
  std::vector<float> values;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) values.push_back(image.value(x, y));
  }
  return values;
}

Job jobOf(std::vector<std::string> overrides) {
  overrides.insert(overrides.begin(), {"output.width=96", "output.height=64"});
  return parseJob(test::baseJobText(), "<test>", overrides);
}

double largestDifference(const std::vector<float>& a, const std::vector<float>& b) {
  double largest = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    largest = std::max(largest, double{std::fabs(a[i] - b[i])});
  return largest;
}

double deviation(const std::vector<float>& values) {
  const double mean = std::accumulate(values.begin(), values.end(), 0.0) / values.size();
  double sum = 0;
  for (const float v : values) sum += (v - mean) * (v - mean);
  return std::sqrt(sum / values.size());
}

// A warp of strength 0 is its source: the field read at the frame's own pixel centres.
std::vector<std::string> throughWarp(const std::string& type, std::vector<std::string> more = {}) {
  std::vector<std::string> overrides = {"pattern.type=warp", "pattern.dimensions=2",
                                        "pattern.strength=[0, 0]", "pattern.velocity=[0]",
                                        "pattern.source.type=\"" + type + "\""};
  for (std::string& key : more) overrides.push_back("pattern.source." + key);
  return overrides;
}

}  // namespace

TEST_CASE("a field read at its texels is its noise rendered at the root", "[pattern][field]") {
  for (const char* type : {"colored", "spectral", "convolution", "integral", "midpoint"}) {
    INFO(type);
    for (const std::int64_t frame : {0, 5}) {
      const std::vector<float> root = valuesOf(
          jobOf({std::string("pattern.type=\"") + type + "\"", "pattern.dimensions=2"}), frame);
      const std::vector<float> field = valuesOf(jobOf(throughWarp(type)), frame);
      const double scale = std::max(1.0, deviation(root));
      CHECK(deviation(root) > 0);
      // Convolution's field tiles, its white noise wrapping around: but for the 3 x 3 box's
      // one pixel along the edges, it is the root's frame.
      const int border = type == std::string("convolution") ? 1 : 0;
      double largest = 0;
      for (int y = border; y < kHeight - border; ++y) {
        for (int x = border; x < kWidth - border; ++x) {
          largest =
              std::max(largest, double{std::fabs(root[y * kWidth + x] - field[y * kWidth + x])});
        }
      }
      CHECK(largest <= 1e-4 * scale);
    }
  }
}

TEST_CASE("a coarser field is its root rendering at that size, read bilinearly",
          "[pattern][field]") {
  // 24 texels across a 96-pixel frame: the root rendered at 24 x 16, and between its texel
  // centres (pixel x at texel (x + 0.5) / 4 - 0.5) a double-precision bilinear reference,
  // wrapping as coloured noise's frames tile.
  constexpr int kTexels = 24, kRows = 16;
  const std::vector<float> field =
      test::renderValues(kTexels, kRows, {"pattern.type=\"colored\"", "pattern.dimensions=2"});
  const std::vector<float> read = valuesOf(jobOf(throughWarp("colored", {"field_width=24"})), 0);
  const auto texel = [&](int i, int j) {
    return double{field[((j + kRows) % kRows) * kTexels + (i + kTexels) % kTexels]};
  };
  double largest = 0;
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      const double u = (x + 0.5) * kTexels / kWidth - 0.5, v = (y + 0.5) * kRows / kHeight - 0.5;
      const int i = static_cast<int>(std::floor(u)), j = static_cast<int>(std::floor(v));
      const double fu = u - i, fv = v - j;
      const double expected = (1 - fv) * ((1 - fu) * texel(i, j) + fu * texel(i + 1, j)) +
                              fv * ((1 - fu) * texel(i, j + 1) + fu * texel(i + 1, j + 1));
      largest = std::max(largest, std::fabs(read[y * kWidth + x] - expected));
    }
  }
  CHECK(largest <= 1e-4 * std::max(1.0, deviation(field)));

  CHECK_THAT(test::jobErrorOf({"pattern.type=fbm", "pattern.noise.type=\"colored\"",
                               "pattern.noise.field_width=2"}),
             Contains("pattern.noise.field_width") && Contains("at least 4"));
  // 65536 x 36864 texels: more than a frame may have.
  CHECK_THAT(test::jobErrorOf({"pattern.type=fbm", "pattern.noise.type=\"colored\"",
                               "pattern.noise.field_width=65536"}),
             Contains("pattern.noise.field_width") && Contains("--max-pixels"));
  CHECK_THAT(test::jobErrorOf({"pattern.type=\"colored\"", "pattern.field_width=64"}),
             Contains("pattern.field_width") && Contains("below the root"));
}

TEST_CASE("fields of frames that tile repeat; the others are mirrored", "[pattern][field]") {
  // The frame spans frequency 4 noise units (4 x 8/3 here): moved by one field, it is the same.
  for (const char* type : {"colored", "spectral", "convolution"}) {
    INFO(type);
    const std::vector<float> field = valuesOf(jobOf(throughWarp(type)), 0);
    std::vector<std::string> moved = throughWarp(type);
    moved.push_back("pattern.offset=[4, 2.6666666666666665]");
    CHECK(largestDifference(field, valuesOf(jobOf(moved), 0)) <= 1e-4 * deviation(field));
    // And across its edges it continues: the last column's neighbour is the first.
    double across = 0, within = 0;
    for (int y = 0; y < kHeight; ++y) {
      across += std::fabs(field[y * kWidth] - field[y * kWidth + kWidth - 1]);
      within += std::fabs(field[y * kWidth + 1] - field[y * kWidth]);
    }
    CHECK(across < 2 * within);
  }

  // Midpoint's field mirrored: the frame moved right by half its width reads texel x at
  // kWidth/2 + x, mirrored at the right edge to kWidth - 1 - (x - kWidth/2).
  const std::vector<float> midpoint = valuesOf(jobOf(throughWarp("midpoint")), 0);
  const std::vector<float> moved = valuesOf(jobOf([] {
                                              auto overrides = throughWarp("midpoint");
                                              overrides.push_back("pattern.offset=[2, 0]");
                                              return overrides;
                                            }()),
                                            0);
  double largest = 0;
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      const int read = x < kWidth / 2 ? x + kWidth / 2 : kWidth - 1 - (x - kWidth / 2);
      largest =
          std::max(largest, double{std::fabs(moved[y * kWidth + x] - midpoint[y * kWidth + read])});
    }
  }
  CHECK(largest <= 1e-4 * std::max(1.0, deviation(midpoint)));
}

TEST_CASE("a warp displaced by convolution noise and turbulence over coloured noise render",
          "[pattern][field]") {
  // The warp moves perlin by a smoothed averaged noise (deviation about 0.02: the strength
  // makes it a good part of a cell).
  const std::vector<float> still =
      valuesOf(jobOf({"pattern.type=warp", "pattern.dimensions=2", "pattern.strength=[0, 0]",
                      "pattern.velocity=[0]", "pattern.source.type=\"perlin\""}),
               0);
  const std::vector<float> warped =
      valuesOf(jobOf({"pattern.type=warp", "pattern.dimensions=2", "pattern.strength=[20, 20]",
                      "pattern.velocity=[0]", "pattern.source.type=\"perlin\"",
                      "pattern.displacement.type=\"convolution\"",
                      "pattern.displacement.filter=\"gaussian\"", "pattern.displacement.sigma=4",
                      "pattern.displacement.iterations=4"}),
               0);
  CHECK(deviation(warped) > 0.1);
  CHECK(largestDifference(still, warped) > 0.1);

  const std::vector<float> turbulence =
      valuesOf(jobOf({"pattern.type=turbulence", "pattern.dimensions=2", "pattern.octaves=4",
                      "pattern.noise.type=\"colored\"", "pattern.noise.alpha=2"}),
               3);
  CHECK(std::all_of(turbulence.begin(), turbulence.end(),
                    [](float v) { return std::isfinite(v) && v >= 0; }));
  CHECK(deviation(turbulence) > 0.05);
}

TEST_CASE("fields animate as at the root, and exactly inside a loop", "[pattern][field]") {
  // Coloured noise draws new white noise every frame, at the root and as a field.
  const Job turbulence = jobOf({"pattern.type=turbulence", "pattern.dimensions=2",
                                "pattern.octaves=3", "pattern.noise.type=\"colored\""});
  CHECK(largestDifference(valuesOf(turbulence, 1), valuesOf(turbulence, 2)) > 0.1);

  // Fire from spectral turbulence loops every 8 frames, the field with it.
  const Job fire = jobOf({"pattern.type=fire", "pattern.loop=8", "pattern.velocity=[0]",
                          "pattern.turbulence.noise.type=\"spectral\""});
  const std::vector<float> first = valuesOf(fire, 1);
  CHECK(valuesOf(fire, 9) == first);
  CHECK(largestDifference(valuesOf(fire, 5), first) > 0.01);

  // A looping root's field likewise.
  const Job looping =
      jobOf({"pattern.type=turbulence", "pattern.dimensions=2", "pattern.octaves=3",
             "pattern.noise.type=\"spectral\"", "pattern.loop=6", "pattern.velocity=[0.5, 0]"});
  CHECK(valuesOf(looping, 2) == valuesOf(looping, 8));
}

TEST_CASE("whole-image children are refused where no field can be", "[pattern][field][job]") {
  CHECK_THAT(test::jobErrorOf(
                 {"pattern.type=fbm", "pattern.dimensions=1", "pattern.noise.type=\"colored\""}),
             Contains("pattern.dimensions") && Contains("[pattern.noise]") && Contains("2D field"));
  // Points have no frame to compute a field over.
  try {
    samplePattern(test::testDevice(),
                  test::patternOf({"pattern.type=fbm", "pattern.dimensions=2",
                                   "pattern.noise.type=\"midpoint\""}),
                  std::vector<double>{0.5, 0.5});
    FAIL("sampled a field");
  } catch (const JobError& error) {
    CHECK(error.key() == "pattern.noise.type");
    CHECK_THAT(error.what(), Contains("whole frames"));
  }
  // A field has no frequency of its own: the frame's places it.
  CHECK_THAT(test::jobErrorOf({"pattern.type=fbm", "pattern.dimensions=2",
                               "pattern.noise.type=\"colored\"", "pattern.noise.frequency=2"}),
             Contains("pattern.noise.frequency") && Contains("unknown key"));
}
