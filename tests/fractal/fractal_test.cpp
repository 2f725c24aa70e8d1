// SPDX-License-Identifier: Apache-2.0
// Fractal sums: one octave is the basis noise, perlin the default basis; turbulence against a
// double-precision sum of the reference noise; auto octaves as defined; fractional octaves,
// hurst; exact octave coordinates far from the origin; gradients against finite differences;
// errors named by their path.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "noisefarm/error.h"
#include "noisefarm/job.h"
#include "noisefarm/renderer.h"
#include "reference/hash_reference.h"
#include "reference/perlin_improved_reference.h"
#include "support/test_device.h"

using namespace noisefarm;
using Catch::Matchers::Contains;

namespace {

using test::patternOf;

std::vector<float> sampleOf(const std::vector<std::string>& overrides,
                            const std::vector<double>& points,
                            std::vector<float>* gradients = nullptr) {
  return samplePattern(test::testDevice(), patternOf(overrides), points, gradients);
}

}  // namespace

TEST_CASE("a fractal of one octave is its basis noise", "[fractal]") {
  for (const char* noise : {"perlin-improved", "simplex", "value", "worley"}) {
    INFO(noise);
    const std::vector<double> points = test::randomPoints(5000, 3, -50, 50);
    const std::vector<float> basis =
        sampleOf({std::string("pattern.type=") + noise, "pattern.seed=4"}, points);
    CHECK(sampleOf({"pattern.type=fbm", "pattern.octaves=1", "pattern.seed=4",
                    std::string("pattern.noise.type=") + noise},
                   points) == basis);
  }
}

TEST_CASE("a fractal, material or warp without a basis of its own uses the hashed perlin",
          "[fractal]") {
  const std::vector<double> points = test::randomPoints(2000, 3, -50, 50);
  // Each pattern without its basis named, and the same with the basis perlin given: equal.
  const std::vector<std::pair<std::vector<std::string>, std::string>> patterns = {
      {{"pattern.type=fbm"}, "pattern.noise.type=perlin"},
      {{"pattern.type=marble"}, "pattern.turbulence.noise.type=perlin"},
      {{"pattern.type=clouds"}, "pattern.fractal.noise.type=perlin"},
      {{"pattern.type=warp"}, "pattern.displacement.noise.type=perlin"}};
  for (const auto& [implicit, basis] : patterns) {
    INFO(implicit.front());
    std::vector<std::string> explicit_basis = implicit;
    explicit_basis.push_back(basis);
    const std::vector<float> values = sampleOf(implicit, points);
    CHECK(values == sampleOf(explicit_basis, points));
    explicit_basis.back() = basis.substr(0, basis.find('=') + 1) + "perlin-improved";
    CHECK(values != sampleOf(explicit_basis, points));
  }
}

TEST_CASE("turbulence is the sum of |noise(2^i x + o_i)| / 2^i of the reference noise",
          "[fractal]") {
  const std::uint32_t seed = 9;
  const std::array<int, 512> perm = reference::perlinPermutation(seed);
  const std::vector<double> points = test::randomPoints(3000, 3, -1000, 1000);
  const std::vector<float> device =
      sampleOf({"pattern.type=turbulence", "pattern.octaves=5",
                "pattern.seed=" + std::to_string(seed), "pattern.noise.type=perlin-improved"},
               points);
  for (std::size_t p = 0; p < device.size(); ++p) {
    double sum = 0;
    for (int i = 0; i < 5; ++i) {
      double q[3];
      for (std::uint32_t axis = 0; axis < 3; ++axis) {
        // Octave i's offset: H(i + H(axis + H(seed))) / 2^20, none for octave 0.
        const std::uint32_t h =
            reference::lowbias32(i + reference::lowbias32(axis + reference::lowbias32(seed)));
        q[axis] = std::ldexp(1.0, i) * points[p * 3 + axis] + (i > 0 ? h / 1048576.0 : 0.0);
      }
      sum += std::fabs(reference::perlinImproved(q[0], q[1], q[2], perm)) / std::ldexp(1.0, i);
    }
    // Octave 4's coordinates reach 16000: float fractions of ~1e-6 cells, times a slope <= 3.
    REQUIRE(device[p] == Approx(sum).margin(2e-5));
  }
}

TEST_CASE("auto octaves sum the octaves a pixel can show", "[fractal]") {
  for (int width : {64, 480, 1920}) {
    for (double lacunarity : {2.0, 3.0}) {
      INFO(width << " pixels, lacunarity " << lacunarity);
      const double footprint = 4.0 / width;  // frequency 4
      int k = 0;  // the smallest integer with lacunarity^-(k+1) < footprint
      while (!(std::pow(lacunarity, -(k + 1)) < footprint)) ++k;
      auto frame = [&](const std::string& octaves) {
        return test::renderValues(width, 8,
                                  {"pattern.type=fbm", "pattern.octaves=" + octaves,
                                   "pattern.lacunarity=" + std::to_string(lacunarity)});
      };
      const std::vector<float> automatic = frame("\"auto\"");
      CHECK(automatic == frame(std::to_string(k + 1)));
      CHECK(automatic != frame(std::to_string(k + 2)));
    }
  }
}

TEST_CASE("auto octaves follow the scale a node is evaluated at", "[fractal]") {
  // Modulated by turbulence at gamma 4: a pixel spans 4 times more of it, so 2 octaves fewer.
  const double footprint = 4.0 * 4.0 / 480;
  int k = 0;
  while (!(std::pow(2.0, -(k + 1)) < footprint)) ++k;
  auto frame = [&](const std::string& octaves) {
    return test::renderValues(480, 8,
                              {"pattern.type=modulate", "pattern.gamma=[4, 4, 4]",
                               "pattern.turbulence.octaves=" + octaves});
  };
  CHECK(frame("\"auto\"") == frame(std::to_string(k + 1)));
  CHECK(frame("\"auto\"") != frame(std::to_string(k + 3)));  // the unscaled footprint's count
}

TEST_CASE("fractional octaves fade the last one in; hurst sets the gain", "[fractal]") {
  const std::vector<double> points = test::randomPoints(2000, 3, -20, 20);
  const std::vector<float> two = sampleOf({"pattern.type=fbm", "pattern.octaves=2"}, points);
  const std::vector<float> three = sampleOf({"pattern.type=fbm", "pattern.octaves=3"}, points);
  const std::vector<float> half = sampleOf({"pattern.type=fbm", "pattern.octaves=2.5"}, points);
  for (std::size_t i = 0; i < points.size() / 3; ++i) {
    REQUIRE(half[i] == Approx(0.5 * (two[i] + three[i])).margin(1e-6));
  }
  CHECK(sampleOf({"pattern.type=fbm", "pattern.hurst=1"}, points) ==
        sampleOf({"pattern.type=fbm", "pattern.gain=0.5"}, points));
  CHECK(sampleOf({"pattern.type=fbm", "pattern.hurst=0.5"}, points) !=
        sampleOf({"pattern.type=fbm", "pattern.gain=0.5"}, points));
}

TEST_CASE("octave coordinates are exact far from the origin", "[fractal]") {
  // A basis of period 256 and lacunarity 2: every octave of x + 2^24 k lands on the same
  // point modulo the period (offsets included), so far frames equal the near one. Octave 7
  // of x ~ 2^26 is at 2^33: beyond any float's integer precision.
  const std::vector<double> near = test::randomPoints(2000, 3, 0, 256);
  std::vector<double> far = near;
  for (std::size_t i = 0; i < far.size(); i += 3) far[i] += 67108864.0;  // 2^26
  const std::vector<std::string> job = {"pattern.type=turbulence", "pattern.octaves=8",
                                        "pattern.noise.period=[256, 256, 256]"};
  const std::vector<float> a = sampleOf(job, near), b = sampleOf(job, far);
  for (std::size_t i = 0; i < a.size(); ++i) REQUIRE(a[i] == Approx(b[i]).margin(1e-5));
}

TEST_CASE("fractal gradients match central differences", "[fractal]") {
  for (const char* fractal : {"fbm", "turbulence", "billow", "ridged"}) {
    for (const char* noise : {"perlin-improved", "simplex"}) {
      INFO(fractal << " of " << noise);
      const std::vector<std::string> job = {std::string("pattern.type=") + fractal,
                                            std::string("pattern.noise.type=") + noise,
                                            "pattern.octaves=4"};
      const double agreement =
          test::gradientAgreement(patternOf(job), test::randomPoints(2000, 3, -30, 30), 2e-4, 2e-2);
      // |n| and the ridge weight's clamp have kinks, where differences across them disagree:
      // at up to a few percent of the points (octave i's |n_i| < h 2^i |grad n_i|). A missing
      // chain-rule factor or sign fails nearly everywhere.
      const bool kinked = std::string(fractal) != "fbm";
      CHECK(agreement >= (kinked ? 0.95 : 0.99));
    }
  }
}

TEST_CASE("fractal errors name the node's path", "[fractal][job]") {
  const auto error = test::jobErrorOf;
  CHECK_THAT(error({"pattern.type=fbm", "pattern.noise.seed=-1"}), Contains("pattern.noise.seed"));
  CHECK_THAT(error({"pattern.type=fbm", "pattern.noise.octaves=3"}),
             Contains("pattern.noise.octaves") && Contains("unknown key"));
  CHECK_THAT(error({"pattern.type=fbm", "pattern.octaves=17"}),
             Contains("pattern.octaves") && Contains("auto"));
  CHECK_THAT(error({"pattern.type=fbm", "pattern.lacunarity=16", "pattern.octaves=10"}),
             Contains("pattern.octaves") && Contains("at most 8"));
  CHECK_THAT(
      error({"pattern.type=turbulence", "pattern.noise.type=\"simplex\"", "pattern.dimensions=1"}),
      Contains("pattern.dimensions") && Contains("[pattern.noise]"));
  // A fractal of a fractal: the inner one's keys are named by their full path.
  CHECK_THAT(error({"pattern.type=fbm", "pattern.noise.type=\"turbulence\"",
                    "pattern.noise.noise.seed=\"x\""}),
             Contains("pattern.noise.noise.seed"));
  // Auto octaves follow a frame's pixels, which sampling points lacks.
  CHECK_THROWS_AS(
      samplePattern(test::testDevice(), patternOf({"pattern.type=fbm", "pattern.octaves=\"auto\""}),
                    std::vector<double>{0.5, 0.5, 0.5}),
      JobError);
}
