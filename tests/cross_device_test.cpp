// SPDX-License-Identifier: Apache-2.0
// Cross-device equality: the frames of one job rendered on each OpenCL device alone, and on all
// of them together, agree within the tolerance docs/noise.md states ("Across devices"). It
// compares whatever devices the process sees: CTest gives it PoCL's pthread and basic devices
// (same compiler, so equal to the bit, but two schedulers' shares to merge), and
// scripts/gpu-check.sh runs it where a GPU's vendor driver sits beside PoCL.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <fmt/format.h>

#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include "noisefarm/output.h"
#include "support/cli_runner.h"

namespace {

namespace test = noisefarm::test;

// docs/noise.md, "Across devices": drivers may round the built-in functions differently (OpenCL
// 1.2 allows up to 4 ulp for sin, cos, exp and log, 16 for pow) and contract a * b + c into an
// FMA, a few ulp a step; through 8 octaves and a colour ramp that stays below 2e-4. A sample
// beyond it is allowed only at a discontinuity (a white or cellular cell's edge, a mask's
// threshold, where a last-bit difference of a coordinate picks the other side): 0.1% of them.
constexpr double kTolerance = 2e-4;
constexpr double kOutlierFraction = 1e-3;

struct Agreement {
  std::size_t outliers = 0;
  std::size_t mismatched_non_finite = 0;
  double largest_difference = 0;
};

Agreement compare(const noisefarm::HostFloats& a, const noisefarm::HostFloats& b) {
  Agreement agreement;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (std::isfinite(a[i]) != std::isfinite(b[i])) {
      ++agreement.mismatched_non_finite;
      continue;
    }
    if (!std::isfinite(a[i])) continue;
    const double difference = std::abs(double(a[i]) - double(b[i]));
    agreement.largest_difference = std::max(agreement.largest_difference, difference);
    if (difference > kTolerance * std::max(1.0, std::abs(double(a[i])))) ++agreement.outliers;
  }
  return agreement;
}

// Frames 1-4 of `job` on `devices` (empty: all), float pixels, the render's --stats JSON.
struct Rendered {
  std::vector<noisefarm::HostFloats> frames;
  nlohmann::json stats;
};

Rendered render(const std::vector<std::string>& job, const std::vector<std::string>& devices) {
  const test::TempDir dir;
  std::vector<std::string> args;
  for (const std::string& id : devices) args.insert(args.end(), {"--device", id});
  args.emplace_back("render");
  args.insert(args.end(), job.begin(), job.end());
  args.insert(args.end(), {"--frames", "1-4", "--preview", "none", "--stats", "stats.json", "--set",
                           "output.width=96", "--set", "output.height=54", "--set",
                           "output.pixel=float", "--set", "output.path=frame.####.exr"});
  const test::CliResult result = test::runCli(args, "", dir.path());
  INFO(result.err);
  REQUIRE(result.exit_code == 0);
  Rendered rendered;
  for (int frame = 1; frame <= 4; ++frame)
    rendered.frames.push_back(
        noisefarm::readExr(dir.path() / fmt::format("frame.{:04}.exr", frame)).rgba);
  rendered.stats = nlohmann::json::parse(test::readFile(dir.path() / "stats.json"));
  return rendered;
}

void requireAgreement(const Rendered& reference, const Rendered& other) {
  REQUIRE(other.frames.size() == reference.frames.size());
  for (std::size_t frame = 0; frame < reference.frames.size(); ++frame) {
    INFO("frame " << frame + 1);
    REQUIRE(other.frames[frame].size() == reference.frames[frame].size());
    const Agreement agreement = compare(reference.frames[frame], other.frames[frame]);
    INFO("largest difference " << agreement.largest_difference);
    CHECK(agreement.mismatched_non_finite == 0);
    CHECK(double(agreement.outliers) <= kOutlierFraction * double(reference.frames[frame].size()));
  }
}

}  // namespace

TEST_CASE("frames agree across devices, alone and together, within the stated tolerance",
          "[cross-device]") {
  const test::CliResult listed = test::runCli({"devices", "--json"});
  REQUIRE(listed.exit_code == 0);
  std::vector<std::string> ids;
  for (const nlohmann::json& device : nlohmann::json::parse(listed.out))
    ids.push_back(device["id"].get<std::string>());
  if (ids.size() < 2) {
    WARN("one OpenCL device: nothing to compare it with");
    return;
  }
  // A lane-form fractal, fire's flow and ramp, a warp, a cellular noise and a whole-image
  // noise's stage (an FFT: the least alike across drivers).
  const std::string examples = (test::sourceDir() / "examples").string();
  const std::vector<std::vector<std::string>> jobs = {{examples + "/fbm.toml"},
                                                      {examples + "/fire.toml"},
                                                      {examples + "/warp-swirl.toml"},
                                                      {"--set", "pattern.type=worley"},
                                                      {"--set", "pattern.type=convolution"}};
  for (const std::vector<std::string>& job : jobs) {
    INFO(job.back());
    const Rendered reference = render(job, {ids.front()});
    for (std::size_t i = 1; i < ids.size(); ++i) {
      INFO("device " << ids[i] << " against " << ids.front());
      requireAgreement(reference, render(job, {ids[i]}));
    }
    INFO("every device together against " << ids.front());
    const Rendered together = render(job, {});
    requireAgreement(reference, together);
    int frames = 0;
    for (const nlohmann::json& device : together.stats["devices"])
      frames += device["frames"].get<int>();
    CHECK(frames == 4);
  }
}
