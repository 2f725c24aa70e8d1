// SPDX-License-Identifier: Apache-2.0
// Properties every registered noise must have, in every dimension and for every choice of each
// enumerated parameter: repeatable, seeded, bounded, finite far away, stationary, periodic when
// asked, with gradients that match central differences of its values, and with the same pixels
// over lanes as in scalars where it has a lane form.
#include <fmt/format.h>
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

#include "noisefarm/fractal_registry.h"
#include "noisefarm/job.h"
#include "noisefarm/noise_registry.h"
#include "noisefarm/pattern.h"
#include "noisefarm/renderer.h"
#include "support/test_device.h"

using namespace noisefarm;

namespace {

struct Case {
  const NoiseInfo* noise;
  int dimensions;
  std::map<std::string, std::string> params;

  std::string name() const {
    std::string text = noise->name + " " + std::to_string(dimensions) + "D";
    for (const auto& [key, value] : params) text += " " + key + "=" + value;
    return text;
  }
  std::vector<float> sample(const std::vector<double>& points, std::uint32_t seed,
                            std::vector<float>* gradients = nullptr) const {
    return test::sample(noise->name, dimensions, points, seed, params, gradients);
  }
  Range range() const { return parseNoiseSpec(noise->name, dimensions, 0, params).range(); }
};

// Every pointwise noise, dimension, and choice of each enumerated parameter (the others at
// defaults). Whole-image noises have their own tests (image_noise_test.cpp).
std::vector<Case> everyCase() {
  std::vector<Case> cases;
  for (const NoiseInfo& noise : noiseRegistry()) {
    if (noise.wholeImage()) continue;
    for (int dims : noise.dimensions) {
      cases.push_back({&noise, dims, {}});
      for (const KeySpec& param : noise.params) {
        for (const std::string& choice : param.choices) {
          if (Value(choice) != param.default_value) {
            cases.push_back({&noise, dims, {{param.name, choice}}});
          }
        }
      }
    }
  }
  return cases;
}

}  // namespace

TEST_CASE("the registry's entries are complete", "[registry]") {
  REQUIRE(!noiseRegistry().empty());
  for (const NoiseInfo& noise : noiseRegistry()) {
    INFO(noise.name);
    CHECK(!noise.summary.empty());
    CHECK(!noise.dimensions.empty());
    CHECK(std::is_sorted(noise.dimensions.begin(), noise.dimensions.end()));
    CHECK(findNoise(noise.name) == &noise);
    for (int dims : noise.dimensions) {
      const Range range = noise.range(dims, parseNoiseSpec(noise.name, dims, 0, {}).params);
      CHECK(range.min < range.max);
    }
    for (int dims : noise.lane_dimensions) CHECK(noise.supports(dims));
    // Lanes gather bytes of a permutation table (NF_LANE_GATHER), never vectors of a gradient one.
    if (!noise.lane_dimensions.empty()) CHECK(!noise.uses_gradients);
  }
  CHECK(findNoise("no-such-noise") == nullptr);
}

TEST_CASE("every noise is repeatable, seeded, bounded and finite", "[sweep][registry]") {
  for (const Case& c : everyCase()) {
    INFO(c.name());
    const Range range = c.range();
    const std::vector<double> points = test::randomPoints(20000, c.dimensions, -100.0, 100.0);
    const std::vector<float> first = c.sample(points, 1);
    CHECK(first == c.sample(points, 1));

    // Another seed changes the noise wherever it is not 0 under both (spot noise is 0 away
    // from every spot, whatever the seed).
    const std::vector<float> other = c.sample(points, 2);
    std::size_t same = 0, zero = 0;
    for (std::size_t i = 0; i < first.size(); ++i) {
      const bool both_zero = first[i] == 0.0f && other[i] == 0.0f;
      zero += both_zero;
      same += first[i] == other[i] && !both_zero;
    }
    CHECK(zero < first.size() / 2);
    CHECK(same < first.size() / 10);

    for (float v : first) {
      REQUIRE(v >= range.min);
      REQUIRE(v <= range.max);
    }
    // Far from the origin: nothing breaks at |x| ~ 1e6 or beyond int32.
    for (double scale : {1e6, 1e10}) {
      const std::vector<double> far = test::randomPoints(5000, c.dimensions, -scale, scale);
      for (float v : c.sample(far, 3)) {
        REQUIRE(std::isfinite(v));
        REQUIRE(v >= range.min);
        REQUIRE(v <= range.max);
      }
    }
  }
}

TEST_CASE("over 1e6 random points up to |x| = 1e6, every noise is finite and in its range",
          "[sweep][registry]") {
  for (const NoiseInfo& noise : noiseRegistry()) {
    if (noise.wholeImage()) continue;
    for (int dims : noise.dimensions) {
      const Case c{&noise, dims, {}};
      INFO(c.name());
      const Range range = c.range();
      const std::vector<float> values =
          c.sample(test::randomPoints(1'000'000, dims, -1e6, 1e6, 99), 7);
      CHECK(std::all_of(values.begin(), values.end(), [](float v) { return std::isfinite(v); }));
      const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
      CHECK(*lo >= range.min);
      CHECK(*hi <= range.max);
    }
  }
}

namespace {

// Every combination of every enumerated parameter's choices (worley's output with its metric),
// the numeric parameters at their defaults.
std::vector<std::map<std::string, std::string>> everyChoice(const NoiseInfo& noise) {
  std::vector<std::map<std::string, std::string>> combinations = {{}};
  for (const KeySpec& param : noise.params) {
    if (param.choices.empty()) continue;
    std::vector<std::map<std::string, std::string>> more;
    for (const auto& combination : combinations) {
      for (const std::string& choice : param.choices) {
        auto with = combination;
        with[param.name] = choice;
        more.push_back(std::move(with));
      }
    }
    combinations = std::move(more);
  }
  return combinations;
}

}  // namespace

TEST_CASE("at every parameter's extremes, every noise's values and gradients are finite",
          "[sweep][registry]") {
  for (const NoiseInfo& noise : noiseRegistry()) {
    if (noise.wholeImage()) continue;
    for (int dims : noise.dimensions) {
      const std::vector<double> points = test::randomPoints(4000, dims, -40.0, 40.0, 31);
      for (const auto& choices : everyChoice(noise)) {
        // The numeric parameters all at their least, then all at their greatest values (each
        // a program to build: one at a time for every choice would take minutes).
        std::vector<std::map<std::string, std::string>> extremes = {choices, choices};
        for (const KeySpec& param : noise.params) {
          if (!param.choices.empty() || !param.min || !param.max) continue;
          for (const int end : {0, 1}) {
            const double bound = end == 0 ? *param.min : *param.max;
            extremes[end][param.name] = param.type == ValueType::kInteger
                                            ? std::to_string(static_cast<std::int64_t>(bound))
                                            : fmt::format("{}", bound);
          }
        }
        for (const auto& params : extremes) {
          const Case c{&noise, dims, params};
          INFO(c.name());
          std::vector<float> gradients;
          const std::vector<float> values = c.sample(points, 9, &gradients);
          CHECK(
              std::all_of(values.begin(), values.end(), [](float v) { return std::isfinite(v); }));
          CHECK(std::all_of(gradients.begin(), gradients.end(),
                            [](float g) { return std::isfinite(g); }));
        }
      }
    }
  }
}

TEST_CASE("every noise is stationary: the same mean and variance everywhere, 0 when symmetric",
          "[sweep][registry]") {
  for (const Case& c : everyCase()) {
    INFO(c.name());
    // Regions of 40000 lattice cells: enough independent cells for a mean within 0.01.
    const double side = std::pow(40000.0, 1.0 / c.dimensions);
    double mean[2], variance[2];
    for (int region = 0; region < 2; ++region) {
      const double origin = region == 0 ? 0.0 : 123456.0;
      const std::vector<double> points =
          test::randomPoints(200000, c.dimensions, origin, origin + side, 17 + region);
      double sum = 0, squares = 0;
      for (float v : c.sample(points, 5)) {
        sum += v;
        squares += double(v) * v;
      }
      const double n = 200000.0;
      mean[region] = sum / n;
      variance[region] = squares / n - mean[region] * mean[region];
    }
    const Range range = c.range();
    if (range.min == -range.max) CHECK(std::fabs(mean[0]) < 0.02);
    CHECK(std::fabs(mean[0] - mean[1]) < 0.02 * (range.max - range.min));
    CHECK(variance[0] > 0.0);
    CHECK(std::fabs(variance[0] / variance[1] - 1.0) < 0.1);
  }
}

TEST_CASE("tileable noises repeat with their period", "[sweep][registry][period]") {
  const std::vector<int> period = {5, 7, 3, 4};
  for (const Case& c : everyCase()) {
    if (!c.noise->tileable) continue;
    INFO(c.name());
    Case tiled = c;
    std::string text;
    for (int a = 0; a < c.dimensions; ++a) text += (a ? "," : "") + std::to_string(period[a]);
    tiled.params["period"] = text;
    const std::vector<double> points = test::randomPoints(5000, c.dimensions, -20.0, 20.0);
    std::vector<double> shifted = points;
    for (std::size_t i = 0; i < shifted.size(); ++i) {
      const int axis = static_cast<int>(i % c.dimensions);
      shifted[i] += period[axis] * double(int(i % 5) - 2);
    }
    const std::vector<float> a = tiled.sample(points, 8), b = tiled.sample(shifted, 8);
    for (std::size_t i = 0; i < a.size(); ++i) REQUIRE(std::fabs(a[i] - b[i]) <= 1e-6);
    CHECK(a != c.sample(points, 8));  // the period changes the noise
  }
}

TEST_CASE("analytic gradients match central differences away from cell faces",
          "[sweep][registry]") {
  // Points stay more than kStep from every lattice cell face. Noises whose cells are not the
  // lattice's (simplex) check their gradients in their own tests.
  constexpr double kStep = 1e-3;
  for (const Case& c : everyCase()) {
    if (!c.noise->lattice_cells) continue;
    INFO(c.name());
    const int dims = c.dimensions;
    std::vector<double> points = test::randomPoints(3000, dims, -50.0, 50.0);
    for (double& x : points) x = std::floor(x) + 0.1 + 0.8 * (x - std::floor(x));
    const double worst = test::gradientError(c.noise->name, dims, points, 4, c.params, kStep);
    CHECK(worst < 1e-3);
  }
}

TEST_CASE("normalize maps the documented range onto [-1, 1]", "[sweep][registry]") {
  for (const Case& c : everyCase()) {
    INFO(c.name());
    Case normalized = c;
    normalized.params["normalize"] = "true";
    const Range range = c.range();
    CHECK(normalized.range().min == -1.0f);
    CHECK(normalized.range().max == 1.0f);
    const std::vector<double> points = test::randomPoints(2000, c.dimensions, -50, 50);
    const std::vector<float> raw = c.sample(points, 6), mapped = normalized.sample(points, 6);
    const double scale = 2.0 / (range.max - range.min), shift = -0.5 * (range.max + range.min);
    for (std::size_t i = 0; i < raw.size(); ++i) {
      REQUIRE(mapped[i] == Approx((raw[i] + shift) * scale).margin(1e-6));
      REQUIRE(std::fabs(mapped[i]) <= 1.0f);
    }
  }
}

TEST_CASE("patterns with a lane form render the same pixels at every lane width",
          "[sweep][registry]") {
  // Each lane noise in each of its lane dimensions, at seed 0 too where it takes a table; with
  // each choice of its enumerated parameters, tiled, at several cells a pixel and under every
  // fractal (an odd lacunarity, far from the origin, where cells are negative), in 3D (or its
  // largest). 67 pixels a row: the last work-item's lanes run past the frame's edge into the
  // padding.
  // Every width on each noise's own pattern; the device's alone on its variants (a compile each).
  struct Case {
    std::vector<std::string> pattern;
    std::vector<int> widths;
  };
  const std::vector<int> every_width = {2, 16}, device_width = {16};
  std::vector<Case> cases;
  for (const NoiseInfo& noise : noiseRegistry()) {
    const std::vector<int>& lane_dims = noise.lane_dimensions;
    const bool has_3d = std::find(lane_dims.begin(), lane_dims.end(), 3) != lane_dims.end();
    for (int dims : lane_dims) {
      const std::string type = fmt::format("\"{}\"", noise.name);
      const std::string dimensions = fmt::format("pattern.dimensions={}", dims);
      cases.push_back({{"pattern.type=" + type, dimensions}, every_width});
      if (noise.uses_permutation)  // seed 0's reference table as well as the other seeds' hash
        cases.push_back({{"pattern.type=" + type, dimensions, "pattern.seed=0"}, device_width});
      if (dims != (has_3d ? 3 : lane_dims.back())) continue;
      for (const KeySpec& param : noise.params) {  // every choice of its enumerated parameters
        for (const std::string& choice : param.choices) {
          if (Value(choice) == param.default_value) continue;
          cases.push_back({{"pattern.type=" + type, dimensions,
                            fmt::format("pattern.{}=\"{}\"", param.name, choice)},
                           device_width});
        }
      }
      if (noise.tileable)
        cases.push_back(
            {{"pattern.type=" + type, dimensions, "pattern.period=[3, 2, 5]"}, device_width});
      // Several cells a pixel: a work-item's lanes span more corners than a table of them holds
      // (kernels/common/lanes.h's nf_lane_table), so each lane hashes its own.
      cases.push_back(
          {{"pattern.type=" + type, dimensions, "pattern.frequency=200"}, device_width});
      for (const FractalInfo& fractal : fractalRegistry()) {
        cases.push_back({{fmt::format("pattern.type=\"{}\"", fractal.name), dimensions,
                          "pattern.noise.type=" + type, "pattern.octaves=5",
                          "pattern.lacunarity=2.37", "pattern.offset=[-1234567.25, 89.5, -7.75]"},
                         device_width});
      }
    }
  }
  REQUIRE(!cases.empty());
  for (const auto& [pattern, widths] : cases) {
    CAPTURE(pattern);
    std::vector<std::string> overrides = {"output.width=67", "output.height=45"};
    overrides.insert(overrides.end(), pattern.begin(), pattern.end());
    const Job job = parseJob(test::baseJobText(), "<test>", overrides);
    FrameRenderer scalar(test::testDevice(), job, {.values = true, .lanes = 1});
    REQUIRE(scalar.lanes() == 1);
    const FrameBuffer expected = scalar.render(3);
    for (int lanes : widths) {
      CAPTURE(lanes);
      FrameRenderer wide(test::testDevice(), job, {.values = true, .lanes = lanes});
      REQUIRE(wide.lanes() == lanes);
      const FrameBuffer image = wide.render(3);
      // The same expressions in the same order: the same bits, where a tolerance of a few
      // rounding steps would hide one lane's point taken for another's no better. But through
      // exp and log (worley's smooth-f1), PoCL's 16-lane ones are its vector math library's,
      // which round the last bits differently from its scalar ones: 4 rounding steps there.
      const bool vector_math = std::find(pattern.begin(), pattern.end(),
                                         "pattern.output=\"smooth-f1\"") != pattern.end();
      const float tolerance = vector_math ? 4 * std::numeric_limits<float>::epsilon() : 0.0f;
      int differing = 0;
      for (int py = 0; py < image.height; ++py) {
        for (int px = 0; px < image.width; ++px) {
          const float value = image.value(px, py), scalar_value = expected.value(px, py);
          differing += !(std::fabs(value - scalar_value) <= tolerance * std::fabs(scalar_value));
        }
      }
      CHECK(differing == 0);
    }
  }
  // Without a lane form (perlin-improved), or with derivatives, one pixel a work-item.
  auto lanesOf = [](std::vector<std::string> overrides) {
    overrides.insert(overrides.begin(), {"output.width=67", "output.height=45"});
    return FrameRenderer(test::testDevice(), parseJob(test::baseJobText(), "<test>", overrides),
                         {.lanes = 16})
        .lanes();
  };
  CHECK(lanesOf({"pattern.type=\"perlin-improved\""}) == 1);
  CHECK(lanesOf({"pattern.type=\"perlin\"", "output.derivatives=true"}) == 1);
}
