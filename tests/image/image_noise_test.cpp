// SPDX-License-Identifier: Apache-2.0
// What every whole-image noise shares: repeatable, seeded, finite and in its range for every
// choice of its parameters; normalisation; derivatives as differences on the pixel lattice;
// frames too large for the device either rendered in bands (convolution, pointwise noises) or
// refused before any file exists; `sample` refusing them; `render --csv`.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "noisefarm/job.h"
#include "noisefarm/noise_registry.h"
#include "noisefarm/output.h"
#include "noisefarm/renderer.h"
#include "support/cli_runner.h"
#include "support/test_device.h"

using namespace noisefarm;
using Catch::Matchers::Contains;

namespace {

// Whether two EXR files hold the same pixels (a bool: Catch would print every float).
bool samePixels(const std::filesystem::path& a, const std::filesystem::path& b) {
  return readExr(a).rgba == readExr(b).rgba;
}

struct Case {
  const NoiseInfo* noise;
  int dimensions;
  std::vector<std::string> params;  // "pattern.key=value"
};

// Every whole-image noise, dimension, and choice of each enumerated parameter.
std::vector<Case> everyCase() {
  std::vector<Case> cases;
  for (const NoiseInfo& noise : noiseRegistry()) {
    if (!noise.wholeImage()) continue;
    for (int dims : noise.dimensions) {
      cases.push_back({&noise, dims, {}});
      for (const KeySpec& param : noise.params) {
        for (const std::string& choice : param.choices) {
          if (Value(choice) != param.default_value) {
            cases.push_back({&noise, dims, {"pattern." + param.name + "=\"" + choice + "\""}});
          }
        }
      }
    }
  }
  return cases;
}

std::vector<std::string> overridesOf(const Case& c, std::uint32_t seed,
                                     const std::vector<std::string>& extra = {}) {
  std::vector<std::string> overrides = {"pattern.type=" + c.noise->name,
                                        "pattern.dimensions=" + std::to_string(c.dimensions),
                                        "pattern.seed=" + std::to_string(seed)};
  overrides.insert(overrides.end(), c.params.begin(), c.params.end());
  overrides.insert(overrides.end(), extra.begin(), extra.end());
  return overrides;
}

std::vector<float> render(const Case& c, std::uint32_t seed, std::int64_t frame,
                          const std::vector<std::string>& extra = {}) {
  return test::renderValues(96, 64, overridesOf(c, seed, extra), frame);
}

}  // namespace

TEST_CASE("every whole-image noise is repeatable, seeded, finite and in its range", "[image]") {
  for (const Case& c : everyCase()) {
    INFO(c.noise->name << " " << c.dimensions << "D "
                       << (c.params.empty() ? "" : c.params.front()));
    const std::vector<float> first = render(c, 1, 0);
    CHECK(first == render(c, 1, 0));
    const std::vector<float> other = render(c, 2, 0);
    std::size_t same = 0;
    for (std::size_t i = 0; i < first.size(); ++i) same += first[i] == other[i];
    CHECK(same < first.size() / 10);
    CHECK(first != render(c, 1, 1));  // frames differ
    const Range range =
        parseJob(test::baseJobText(), "<test>", overridesOf(c, 1)).pattern.root.noise.range();
    for (float v : first) {
      REQUIRE(std::isfinite(v));
      REQUIRE(v >= range.min);
      REQUIRE(v <= range.max);
    }
    for (float v : render(c, 1, 0, {"pattern.normalize=true"})) {
      REQUIRE(v >= -1.0f);
      REQUIRE(v <= 1.0f);
    }
  }
}

TEST_CASE("whole-image derivatives are central differences on the pixel lattice", "[image]") {
  const Job job = parseJob(test::baseJobText(), "<test>",
                           std::vector<std::string>{"pattern.type=spectral", "output.width=40",
                                                    "output.height=30", "output.derivatives=true"});
  FrameRenderer renderer(test::testDevice(), job, {.values = true});
  const FrameBuffer image = renderer.render(3);
  for (int y = 1; y < 29; ++y) {
    for (int x = 1; x < 39; ++x) {
      const float* g = image.gradient(x, y);
      REQUIRE(g[0] == Approx((image.value(x + 1, y) - image.value(x - 1, y)) / 2).margin(1e-6));
      // Noise-space y points up: the row above is ahead.
      REQUIRE(g[1] == Approx((image.value(x, y - 1) - image.value(x, y + 1)) / 2).margin(1e-6));
    }
  }
  CHECK(image.gradient(0, 5)[0] == Approx(image.value(1, 5) - image.value(0, 5)).margin(1e-6));
}

TEST_CASE("frames larger than the device allocates or --max-tile render in bands, or are refused",
          "[image][cli]") {
  // 600 x 500 pixels of RGBA floats are 4.6 MiB: with a 1 MiB limit, bands of ~100 rows.
  const std::vector<std::string> size = {
      "--set", "output.width=600", "--set", "output.height=500", "--frames", "2", "--csv",
      "--set", "preview.png=false"};
  for (const char* type : {"convolution", "perlin-improved"}) {
    INFO(type);
    test::TempDir whole, banded;
    std::vector<std::string> args = {"render", "--set", std::string("pattern.type=") + type};
    args.insert(args.end(), size.begin(), size.end());
    REQUIRE(test::runCli(args, "", whole.path()).exit_code == 0);
    const test::CliResult result =
        test::runCli(args, "", banded.path(), {"NOISEFARM_MAX_ALLOCATION_MIB=1"});
    REQUIRE(result.exit_code == 0);
    CHECK(test::readFile(banded.path() / "out/noise.0002.csv") ==
          test::readFile(whole.path() / "out/noise.0002.csv"));
    CHECK(samePixels(banded.path() / "out/noise.0002.exr", whole.path() / "out/noise.0002.exr"));
    // The same in tiles of the user's size (about 53 rows), on two devices at once.
    test::TempDir tiled;
    args.insert(args.end(), {"--max-tile", "32000"});
    REQUIRE(test::runCli(args, "", tiled.path(), {"POCL_DEVICES=pthread pthread"}).exit_code == 0);
    CHECK(test::readFile(tiled.path() / "out/noise.0002.csv") ==
          test::readFile(whole.path() / "out/noise.0002.csv"));
    CHECK(samePixels(tiled.path() / "out/noise.0002.exr", whole.path() / "out/noise.0002.exr"));
  }
  for (const char* type : {"colored", "spectral", "integral", "midpoint"}) {
    INFO(type);
    test::TempDir folder;
    std::vector<std::string> args = {"render", "--set", std::string("pattern.type=") + type};
    args.insert(args.end(), size.begin(), size.end());
    const test::CliResult result =
        test::runCli(args, "", folder.path(), {"NOISEFARM_MAX_ALLOCATION_MIB=1"});
    CHECK(result.exit_code == 1);
    CHECK_THAT(result.err, Contains("600x500 frame") && Contains("MiB") &&
                               Contains("allocates at once (1 MiB)"));
    CHECK(folder.files().empty());
  }
}

TEST_CASE("sample refuses whole-image noises; render --csv writes their values", "[image][cli]") {
  const test::CliResult sample = test::runCli({"sample", "--noise", "colored"}, "0.5\n");
  CHECK(sample.exit_code == 2);
  CHECK_THAT(sample.err, Contains("whole-image noise") && Contains("render"));

  test::TempDir folder;
  const test::CliResult render = test::runCli(
      {"render", "--set", "pattern.type=colored", "--set", "pattern.dimensions=1", "--set",
       "output.width=256", "--set", "output.height=1", "--frames", "1", "--csv"},
      "", folder.path());
  REQUIRE(render.exit_code == 0);
  std::istringstream csv(test::readFile(folder.path() / "out/noise.0001.csv"));
  std::string line;
  std::getline(csv, line);
  CHECK(line == "x,value");
  int rows = 0;
  while (std::getline(csv, line)) {
    CHECK(line.starts_with(std::to_string(rows) + ","));
    ++rows;
  }
  CHECK(rows == 256);
}

TEST_CASE("whole-image noise parameters out of range are job errors with exit code 2",
          "[image][cli][job]") {
  for (const char* bad : {"pattern.alpha=3.5", "pattern.alpha=-0.1"}) {
    test::TempDir folder;
    const test::CliResult result =
        test::runCli({"render", "--set", "pattern.type=colored", "--set", bad}, "", folder.path());
    CHECK(result.exit_code == 2);
    CHECK_THAT(result.err, Contains("pattern.alpha") && Contains("[0, 3]"));
    CHECK(folder.files().empty());
  }
}
