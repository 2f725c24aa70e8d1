// SPDX-License-Identifier: Apache-2.0
// The fire material: its formula of the rising turbulence, determinism, exact loops, that it
// rises at its speed, premultiplied HDR colour, a flame that fades with height, the two bases,
// and what other tools read of its frames.
#include <ImfRgbaFile.h>
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <numeric>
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

constexpr int kWidth = 160, kHeight = 90;  // 40 pixels a noise-space unit at frequency 4

// The fire of the built-in default job (a looping row of flames) with `overrides`.
Job fireJob(const std::vector<std::string>& overrides) {
  std::vector<std::string> all = {"output.width=" + std::to_string(kWidth),
                                  "output.height=" + std::to_string(kHeight)};
  all.insert(all.end(), overrides.begin(), overrides.end());
  return parseJob(defaultJobText(), "<test>", all);
}

std::vector<float> valuesOf(const FrameBuffer& image) {
  std::vector<float> values;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) values.push_back(image.value(x, y));
  }
  return values;
}

double meanAbsoluteDifference(const std::vector<float>& a, const std::vector<float>& b) {
  double sum = 0;
  for (std::size_t i = 0; i < a.size(); ++i) sum += std::fabs(double{a[i]} - b[i]);
  return sum / static_cast<double>(a.size());
}

}  // namespace

TEST_CASE("fire is its flame profile carved by the turbulence", "[pattern][fire]") {
  // At frame 0 the turbulence has not moved: t(scale p), scale (2.5, 1.5, 1).
  const PatternNode fire = test::patternOf(
      {"pattern.type=fire", "pattern.strength=0.9", "pattern.turbulence.octaves=4"});
  const PatternNode turbulence = test::patternOf(
      {"pattern.type=turbulence", "pattern.octaves=4", "pattern.noise.type=simplex"});
  const PatternNode point = test::patternOf({"pattern.type=fire", "pattern.base=point",
                                             "pattern.width=1.5", "pattern.turbulence.octaves=4"});
  const std::vector<double> points = test::randomPoints(3000, 3, -2, 2);
  std::vector<double> scaled = points;
  for (std::size_t i = 0; i < scaled.size(); i += 3) {
    scaled[i] *= 2.5;
    scaled[i + 1] *= 1.5;
  }
  const std::vector<float> t = samplePattern(test::testDevice(), turbulence, scaled);
  const std::vector<float> line = samplePattern(test::testDevice(), fire, points);
  const std::vector<float> single = samplePattern(test::testDevice(), point, points);
  for (std::size_t i = 0; i < t.size(); ++i) {
    const double x = points[i * 3], h = (points[i * 3 + 1] + 1) / 1.6;
    const double rise = h >= 0 ? h : -10 * h;
    const double outside = std::max(std::fabs(x) - 1.5, 0.0) / 0.4;
    const double expected =
        std::max(1 - rise - outside * outside - 0.9 * (0.25 + std::max(h, 0.0)) * t[i], 0.0);
    REQUIRE(line[i] == Approx(expected).margin(1e-4));
    const double across = 2 * x / 1.5;
    const double carved = 1.2 * (0.25 + std::max(h, 0.0)) * t[i];
    REQUIRE(single[i] == Approx(std::max(1 - rise - across * across - carved, 0.0)).margin(1e-4));
  }
  CHECK(test::gradientAgreement(fire, test::randomPoints(1000, 3, -1.5, 1.5), 2e-4, 3e-2) > 0.95);
}

TEST_CASE("fire renders the same bits every time", "[pattern][fire]") {
  const Job job = fireJob({});
  FrameRenderer first(test::testDevice(), job), second(test::testDevice(), job);
  const FrameBuffer a = first.render(5);
  CHECK(std::ranges::equal(first.render(5).rgba, a.rgba));
  CHECK(std::ranges::equal(second.render(5).rgba, a.rgba));
}

TEST_CASE("fire renders the same on two devices, within float rounding", "[pattern][fire][cli]") {
  // PoCL's CPU device twice: two devices of one machine, each its own queue and programs.
  std::vector<std::vector<Imf::Rgba>> frames;
  for (const char* device : {"0:0", "0:1"}) {
    test::TempDir dir;
    const test::CliResult render =
        test::runCli({"--quiet", "--device", device, "render", "--frames", "3", "--preview", "none",
                      "--set", "output.width=96", "--set", "output.height=54"},
                     "", dir.path(), {"POCL_DEVICES=pthread pthread"});
    INFO(render.err);
    REQUIRE(render.exit_code == 0);
    Imf::RgbaInputFile file((dir.path() / "out/fire.0003.exr").c_str());
    std::vector<Imf::Rgba> pixels(96 * 54);
    file.setFrameBuffer(pixels.data(), 1, 96);
    file.readPixels(0, 53);
    frames.push_back(pixels);
  }
  double worst = 0;
  for (std::size_t i = 0; i < frames[0].size(); ++i) {
    const Imf::Rgba& a = frames[0][i];
    const Imf::Rgba& b = frames[1][i];
    for (float d : {a.r - b.r, a.g - b.g, a.b - b.b, a.a - b.a}) {
      worst = std::max(worst, std::fabs(double{d}) / std::max(1.0f, std::fabs(float{a.r})));
    }
  }
  CHECK(worst <= 1e-3);  // half's rounding
}

TEST_CASE("fire with loop = N repeats every N frames without a jump", "[pattern][fire]") {
  constexpr int kLoop = 12;
  // Slow and coarse, so that consecutive frames are alike and a jump would stand out.
  const Job job = fireJob({"pattern.loop=" + std::to_string(kLoop), "pattern.speed=0.3",
                           "pattern.evolution=0.1", "pattern.turbulence.octaves=3"});
  FrameRenderer renderer(test::testDevice(), job, {.values = true});
  std::vector<std::vector<float>> frames;
  for (int frame = 0; frame <= kLoop; ++frame) frames.push_back(valuesOf(renderer.render(frame)));
  CHECK(frames[kLoop] == frames[0]);
  CHECK(valuesOf(renderer.render(kLoop + 5)) == frames[5]);
  // Frame N - 1 to frame N (= 0) is a step like any other.
  std::vector<double> steps;
  for (int frame = 0; frame + 1 < kLoop; ++frame) {
    steps.push_back(meanAbsoluteDifference(frames[frame], frames[frame + 1]));
  }
  const double wrap = meanAbsoluteDifference(frames[kLoop - 1], frames[0]);
  CHECK(wrap > 0);
  CHECK(wrap <= *std::max_element(steps.begin(), steps.end()));
  std::nth_element(steps.begin(), steps.begin() + steps.size() / 2, steps.end());
  CHECK(wrap <= 1.5 * steps[steps.size() / 2]);
  // Without a loop, frame N is not frame 0.
  FrameRenderer open(test::testDevice(), fireJob({"pattern.loop=0"}), {.values = true});
  CHECK(valuesOf(open.render(kLoop)) != valuesOf(open.render(0)));
}

namespace {

// The mean edge detail of frame `frame`'s luminance, |dL/dx| + |dL/dy| a pixel: what an artist
// sees as sharp or soft flames.
double edgeDetail(const FrameBuffer& image) {
  const auto luminance = [&](int x, int y) {
    const float* p = image.pixel(x, y);
    return 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2];
  };
  double sum = 0;
  for (int y = 0; y + 1 < image.height; ++y) {
    for (int x = 0; x + 1 < image.width; ++x) {
      sum += std::fabs(luminance(x + 1, y) - luminance(x, y)) +
             std::fabs(luminance(x, y + 1) - luminance(x, y));
    }
  }
  return sum / ((image.width - 1.0) * (image.height - 1.0));
}

// The largest over the smallest edge detail of frames 1 to `loop` of `job`.
double detailSwing(const Job& job, int loop) {
  FrameRenderer renderer(test::testDevice(), job, {});
  std::vector<double> details;
  for (int frame = 1; frame <= loop; ++frame) details.push_back(edgeDetail(renderer.render(frame)));
  const auto [least, most] = std::minmax_element(details.begin(), details.end());
  return *most / *least;
}

}  // namespace

TEST_CASE("looping fire and clouds keep their detail through the loop", "[pattern][fire]") {
  // The default job's fire at a quarter of its size (1.49 with two copies crossfaded), and
  // examples/clouds.toml's clouds.
  CHECK(detailSwing(parseJob(defaultJobText(), "<test>",
                             std::vector<std::string>{"output.width=240", "output.height=135"}),
                    48) <= 1.15);
  const std::string clouds = test::readFile(test::sourceDir() / "examples/clouds.toml");
  // At 16 times its frequency, so that a frame holds enough clouds for its detail not to
  // follow the few that drift in and out: at its own, 2.5 cells across, the detail swings once
  // a loop with them (1.35 at 1280 x 720), however the loop is made.
  CHECK(detailSwing(parseJob(clouds, "clouds.toml",
                             std::vector<std::string>{"output.width=320", "output.height=180",
                                                      "pattern.frequency=40"}),
                    96) <= 1.15);
}

TEST_CASE("any animated pattern loops with pattern.loop, as detailed in every frame",
          "[pattern][fire][loop]") {
  // fBm drifting and evolving, looped every 24 frames by the fire's flow around the root.
  const Job job =
      parseJob(test::baseJobText(), "<test>",
               std::vector<std::string>{"output.width=240", "output.height=135", "pattern.type=fbm",
                                        "pattern.frequency=12", "pattern.velocity=[0.3, 0, 0.5]",
                                        "pattern.loop=24"});
  FrameRenderer renderer(test::testDevice(), job, {.values = true});
  const std::vector<float> first = valuesOf(renderer.render(1));
  CHECK(valuesOf(renderer.render(25)) == first);
  CHECK(valuesOf(renderer.render(13)) != first);
  CHECK(detailSwing(job, 24) <= 1.15);
  // It moves with the velocity: frame 1 of the loop is where the unlooped pattern is at some
  // time, not still.
  CHECK(valuesOf(renderer.render(2)) != first);

  CHECK_THAT(test::jobErrorOf({"pattern.loop=24", "pattern.velocity=[0]"}),
             Contains("pattern.loop") && Contains("velocity"));
  CHECK_THAT(test::jobErrorOf({"pattern.loop=24", "pattern.type=\"colored\""}),
             Contains("pattern.loop") && Contains("pixel lattice"));
  // Three copies cost three times: 353 nodes a sample pass alone, not looped.
  const std::vector<std::string> costly = {"pattern.type=fbm", "pattern.octaves=8",
                                           "pattern.noise.type=\"warp\"", "pattern.noise.depth=2"};
  CHECK(test::jobErrorOf(costly).empty());
  std::vector<std::string> looped = costly;
  looped.insert(looped.end(), {"pattern.loop=24"});
  CHECK_THAT(test::jobErrorOf(looped), Contains("pattern.loop") && Contains("three times"));
}

TEST_CASE("fire rises at its speed", "[pattern][fire]") {
  // 2 units a second at 24 fps and 40 pixels a unit: 4 frames rise 13.3 pixels.
  const Job job = fireJob({"pattern.loop=0", "pattern.speed=2", "pattern.evolution=0.2"});
  FrameRenderer renderer(test::testDevice(), job, {.values = true});
  // What moves: each frame less the mean of frames spread over 2 seconds (the static profile).
  std::vector<std::vector<float>> frames;
  for (int frame = 0; frame < 48; frame += 4) frames.push_back(valuesOf(renderer.render(frame)));
  std::vector<double> mean(frames[0].size());
  for (const auto& frame : frames) {
    for (std::size_t i = 0; i < mean.size(); ++i) mean[i] += frame[i] / double(frames.size());
  }
  int best = 0;
  double best_correlation = -1e300;
  for (int rise = -20; rise <= 20; ++rise) {
    double sum = 0;
    int count = 0;
    for (int y = 20; y < kHeight - 20; ++y) {
      for (int x = 0; x < kWidth; ++x) {
        // Frame 4 at row y is frame 0 at row y + rise, if the field rose by `rise` rows.
        const std::size_t later = static_cast<std::size_t>(y) * kWidth + x;
        const std::size_t earlier = static_cast<std::size_t>(y + rise) * kWidth + x;
        sum += (frames[1][later] - mean[later]) * (frames[0][earlier] - mean[earlier]);
        ++count;
      }
    }
    if (sum / count > best_correlation) {
      best_correlation = sum / count;
      best = rise;
    }
  }
  CHECK(best > 0);
  CHECK(std::abs(best - 13.3) <= 2);
}

TEST_CASE("fire is premultiplied, HDR in its core, and fades with height", "[pattern][fire]") {
  const Job job = fireJob({});
  FrameRenderer renderer(test::testDevice(), job, {.values = true});
  const FrameBuffer image = renderer.render(1);
  bool hdr = false;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const float* p = image.pixel(x, y);
      if (p[3] == 0.0f) REQUIRE((p[0] == 0.0f && p[1] == 0.0f && p[2] == 0.0f));
      REQUIRE(p[3] >= 0.0f);
      REQUIRE(p[3] <= 1.0f);
      hdr = hdr || p[0] > 1.0f;
    }
  }
  CHECK(hdr);
  // The base is at y = -1, 5 pixels above the bottom; the mean falls band by band above it.
  std::vector<double> bands;
  const int base_row = kHeight - 5;
  for (int band = 0; band < 6; ++band) {
    double sum = 0;
    int count = 0;
    for (int y = base_row - 10 * (band + 1); y < base_row - 10 * band; ++y) {
      for (int x = 0; x < image.width; ++x, ++count) sum += image.value(x, y);
    }
    bands.push_back(sum / count);
  }
  INFO(bands[0] << " " << bands[1] << " " << bands[2] << " " << bands[3] << " " << bands[4]);
  for (std::size_t band = 1; band < bands.size(); ++band) CHECK(bands[band] < bands[band - 1]);
}

TEST_CASE("a point base is one flame; a line base burns along its width", "[pattern][fire]") {
  for (const std::string base : {"line", "point"}) {
    INFO(base);
    const Job job = fireJob({"pattern.base=" + base, "pattern.width=1"});
    FrameRenderer renderer(test::testDevice(), job, {.values = true});
    const FrameBuffer image = renderer.render(1);
    // Along the row just above the base: lit within the width only (0.5 units = 20 pixels
    // from the centre, and a line's rounded ends a quarter height more).
    double inside = 0, outside = 0;
    const int row = kHeight - 8;
    for (int x = 0; x < kWidth; ++x) {
      const double from_axis = std::fabs(x + 0.5 - kWidth / 2.0);
      if (from_axis < 15) inside += image.value(x, row);
      if (from_axis > 40) outside += image.value(x, row);
    }
    CHECK(inside > 5);
    CHECK(outside == 0);
  }
  CHECK_THAT(test::jobErrorOf({"pattern.type=fire", "pattern.base=star"}),
             Contains("pattern.base") && Contains("line | point"));
}

TEST_CASE("exrheader, oiiotool and ffmpeg read a fire sequence", "[pattern][fire][cli]") {
  test::TempDir dir;
  const test::CliResult render =
      test::runCli({"--quiet", "render", "--frames", "1-3", "--set", "output.width=96", "--set",
                    "output.height=54", "--set", "preview.mp4=false", "--set", "preview.gif=false"},
                   "", dir.path());
  REQUIRE(render.exit_code == 0);
  for (const char* frame : {"out/fire.0001.exr", "out/fire.0002.exr", "out/fire.0003.exr"}) {
    INFO(frame);
    const std::string path = (dir.path() / frame).string();
    const test::CliResult header = test::runProgram("exrheader", {path});
    CHECK(header.exit_code == 0);
    CHECK_THAT(header.out, Contains("A, 16-bit floating-point"));
    const test::CliResult stats = test::runProgram("oiiotool", {"--stats", path});
    INFO(stats.err);
    CHECK(stats.exit_code == 0);
    CHECK_THAT(stats.out, Contains("Stats Max"));
  }
  const test::CliResult ffmpeg = test::runProgram(
      "ffmpeg", {"-v", "error", "-y", "-apply_trc", "iec61966_2_1", "-start_number", "1", "-i",
                 (dir.path() / "out/fire.%04d.exr").string(), "-pix_fmt", "yuv420p",
                 (dir.path() / "fire.mp4").string()});
  INFO(ffmpeg.err);
  CHECK(ffmpeg.exit_code == 0);
  CHECK(std::filesystem::file_size(dir.path() / "fire.mp4") > 0);
}

TEST_CASE("fire burns a mask's light and rises a flame height above it", "[pattern][fire]") {
  // A mask 2 units wide and 1 high, light in its middle half (x in [-0.5, 0.5]) and lower half.
  test::TempDir dir;
  const std::filesystem::path mask = dir.path() / "mask.png";
  std::vector<std::uint8_t> grey(64 * 32, 0);
  for (int y = 16; y < 32; ++y) {
    for (int x = 16; x < 48; ++x) grey[y * 64 + x] = 255;
  }
  REQUIRE(test::writeTestPng(mask, 64, 32, PNG_FORMAT_GRAY, grey));
  // Its bottom edge on (0, -1), so the light spans y in [-1, -0.5]; flames 0.5 high.
  const PatternNode fire = test::patternOf(
      {"pattern.type=fire", "pattern.base=mask", "pattern.mask=\"" + mask.string() + "\"",
       "pattern.width=2", "pattern.height=0.5", "pattern.strength=0"});
  auto at = [&](double x, double y) {
    const std::vector<double> point = {x, y, 0};
    return samplePattern(test::testDevice(), fire, point).front();
  };
  // Without carving (strength 0) the value is the profile: 1 on the light, 1 - rise above it.
  CHECK(at(0, -0.75) == Approx(1).margin(1e-6));
  CHECK(at(0, -0.5 + 0.25) == Approx(0.5).margin(1.0 / 32 + 1e-3));
  CHECK(at(0, -0.5 + 0.6) == 0.0f);  // more than a flame height above the light
  CHECK(at(0.8, -0.75) == 0.0f);     // beside it
  CHECK(at(0, -1.2) == 0.0f);        // below the mask
  CHECK(at(0, -0.5 + 0.1) > at(0, -0.5 + 0.3));
  const auto error = test::jobErrorOf;
  CHECK_THAT(error({"pattern.type=fire", "pattern.base=mask"}),
             Contains("pattern.mask") && Contains("mask image"));
  CHECK_THAT(error({"pattern.type=fire", "pattern.mask=\"" + mask.string() + "\""}),
             Contains("pattern.mask") && Contains("base = \"mask\""));
  CHECK_THAT(error({"pattern.type=fire", "pattern.base=mask", "pattern.mask=\"missing.png\""}),
             Contains("pattern.mask") && Contains("no such file"));
}
