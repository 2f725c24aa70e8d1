// SPDX-License-Identifier: Apache-2.0
// Composition nodes: explicit functions against their formulas; warps and modulations against
// their definitions evaluated from their parts; zero strength returns the source exactly;
// gradients through them; errors by path.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <string>
#include <vector>

#include "noisefarm/error.h"
#include "noisefarm/job.h"
#include "noisefarm/renderer.h"
#include "support/test_device.h"

using namespace noisefarm;
using Catch::Matchers::Contains;

namespace {

using test::patternOf;

std::vector<float> sampleOf(const PatternNode& node, const std::vector<double>& points,
                            std::vector<float>* gradients = nullptr) {
  return samplePattern(test::testDevice(), node, points, gradients);
}

constexpr double kPi = std::numbers::pi;

}  // namespace

TEST_CASE("explicit functions are their formulas", "[pattern]") {
  using F = std::function<double(const double*)>;
  const std::vector<std::pair<std::string, F>> functions = {
      {"identity", [](const double* p) { return p[0]; }},
      {"x", [](const double* p) { return p[0]; }},
      {"ramp", [](const double* p) { return p[0] - std::floor(p[0]); }},
      {"sine", [](const double* p) { return std::sin(2 * kPi * p[0]); }},
      {"rings", [](const double* p) { return std::sin(2 * kPi * std::hypot(p[0], p[1])); }},
      {"radial-xz", [](const double* p) { return std::hypot(p[0], p[2]); }},
      {"sin-x", [](const double* p) { return std::sin(p[0]); }},
      {"abs-sin-x", [](const double* p) { return std::fabs(std::sin(p[0])); }},
  };
  const std::vector<double> points = test::randomPoints(2000, 3, -5, 5);
  for (const auto& [name, formula] : functions) {
    INFO(name);
    std::vector<float> gradients;
    const std::vector<float> values =
        sampleOf(patternOf({"pattern.type=" + name}), points, &gradients);
    std::size_t smooth = 0;
    for (std::size_t i = 0; i < values.size(); ++i) {
      const double* p = &points[i * 3];
      REQUIRE(values[i] == Approx(formula(p)).margin(2e-5));
      // The gradient against central differences of the formula (the ramp's jumps and |sin|'s
      // kinks aside).
      bool close = true;
      for (int axis = 0; axis < 3; ++axis) {
        double ahead[3] = {p[0], p[1], p[2]}, behind[3] = {p[0], p[1], p[2]};
        ahead[axis] += 1e-5;
        behind[axis] -= 1e-5;
        const double difference = (formula(ahead) - formula(behind)) / 2e-5;
        close = close && std::fabs(gradients[i * 3 + axis] - difference) <
                             1e-3 * std::max(1.0, std::fabs(difference));
      }
      smooth += close;
    }
    CHECK(smooth >= values.size() * 99 / 100);
  }
}

TEST_CASE("a warp of zero strength is its source, bit for bit", "[pattern]") {
  const std::vector<std::string> source = {"pattern.type=fbm", "pattern.octaves=3"};
  const std::vector<float> plain = test::renderValues(96, 64, source);
  CHECK(test::renderValues(
            96, 64,
            {"pattern.type=warp", "pattern.strength=[0, 0, 0, 0]", "pattern.source.type=fbm",
             "pattern.source.octaves=3", "pattern.depth=3"}) == plain);
}

TEST_CASE("a warp is its source at p + strength t(scale p), iterated", "[pattern]") {
  const std::vector<double> strength = {0.7, -0.4, 0.25};
  const double scale = 1.5;
  const std::vector<std::string> warp = {"pattern.type=warp", "pattern.strength=[0.7, -0.4, 0.25]",
                                         "pattern.scale=1.5", "pattern.source.type=simplex",
                                         "pattern.displacement.type=perlin-classic"};
  const PatternNode source = patternOf({"pattern.type=simplex"});
  const PatternNode displacement = patternOf({"pattern.type=perlin-classic"});
  const std::vector<double> points = test::randomPoints(1000, 3, -20, 20);
  for (int depth : {1, 2}) {
    INFO("depth " << depth);
    std::vector<double> warped = points;
    for (int k = 0; k < depth; ++k) {
      std::vector<double> next = points;
      for (int axis = 0; axis < 3; ++axis) {
        // Axis a's displacement: the node 1000 (a + 1) cells away.
        std::vector<double> at(warped.size());
        for (std::size_t i = 0; i < at.size(); ++i) {
          at[i] = scale * warped[i] + 1000.0 * (axis + 1);
        }
        const std::vector<float> t = sampleOf(displacement, at);
        for (std::size_t i = 0; i < t.size(); ++i) next[i * 3 + axis] += strength[axis] * t[i];
      }
      warped = next;
    }
    std::vector<std::string> job = warp;
    job.push_back("pattern.depth=" + std::to_string(depth));
    const std::vector<float> device = sampleOf(patternOf(job), points);
    const std::vector<float> expected = sampleOf(source, warped);
    for (std::size_t i = 0; i < device.size(); ++i) {
      REQUIRE(device[i] == Approx(expected[i]).margin(1e-4));
    }
  }
}

TEST_CASE("the modulating form is f(alpha p + beta t(gamma p))", "[pattern]") {
  const PatternNode turbulence = patternOf({"pattern.type=turbulence", "pattern.octaves=4"});
  const PatternNode modulate = patternOf(
      {"pattern.type=modulate", "pattern.function=\"radial-xz\"", "pattern.alpha=[1, 0, 2]",
       "pattern.beta=[0.5, 0, -1]", "pattern.gamma=[2, 2, 0.5]", "pattern.turbulence.octaves=4"});
  const std::vector<double> points = test::randomPoints(2000, 3, -8, 8);
  std::vector<double> scaled = points;
  for (std::size_t i = 0; i < scaled.size(); i += 3) {
    scaled[i] *= 2;
    scaled[i + 1] *= 2;
    scaled[i + 2] *= 0.5;
  }
  const std::vector<float> t = sampleOf(turbulence, scaled);
  const std::vector<float> device = sampleOf(modulate, points);
  for (std::size_t i = 0; i < device.size(); ++i) {
    const double x = points[i * 3] + 0.5 * t[i], z = 2 * points[i * 3 + 2] - t[i];
    REQUIRE(device[i] == Approx(std::hypot(x, z)).margin(2e-5));
  }
}

TEST_CASE("materials are their formulas of position and their child field", "[pattern]") {
  const std::vector<double> points = test::randomPoints(2000, 3, -6, 6);
  struct Material {
    std::vector<std::string> job;
    std::vector<std::string> child;  // the same field alone
    std::function<double(const double*, double)> formula;
  };
  const std::vector<Material> materials = {
      {{"pattern.type=marble", "pattern.bands=0.7", "pattern.strength=3"},
       {"pattern.type=turbulence"},
       [](const double* p, double t) { return std::sin(2 * kPi * 0.7 * p[1] + 3 * t); }},
      {{"pattern.type=wood", "pattern.rings=2", "pattern.grain=0.5"},
       {"pattern.type=fbm"},
       [](const double* p, double t) {
         return std::sin(2 * kPi * 2 * std::hypot(p[0], p[2]) + 0.5 * t);
       }},
      {{"pattern.type=clouds", "pattern.coverage=0.3", "pattern.softness=0.25"},
       {"pattern.type=fbm"},
       [](const double*, double t) { return std::clamp((t - 0.4) * 4, 0.0, 1.0); }},
  };
  for (const Material& material : materials) {
    INFO(material.job.front());
    const std::vector<float> device = sampleOf(patternOf(material.job), points);
    const std::vector<float> t = sampleOf(patternOf(material.child), points);
    for (std::size_t i = 0; i < device.size(); ++i) {
      REQUIRE(device[i] == Approx(material.formula(&points[i * 3], t[i])).margin(1e-4));
    }
  }
}

TEST_CASE("gradients flow through warps, modulations and materials", "[pattern]") {
  const std::vector<std::vector<std::string>> jobs = {
      {"pattern.type=warp", "pattern.source.type=simplex", "pattern.depth=2",
       "pattern.displacement.octaves=3"},
      {"pattern.type=modulate", "pattern.function=\"sin-x\"", "pattern.alpha=[2, 1, 0]",
       "pattern.beta=[3, 1, 0]", "pattern.turbulence.type=fbm"},
      {"pattern.type=marble"},
      {"pattern.type=wood"},
      {"pattern.type=clouds"},
  };
  for (const auto& job : jobs) {
    INFO(job.front());
    const double agreement =
        test::gradientAgreement(patternOf(job), test::randomPoints(1000, 3, -10, 10), 2e-4, 3e-2);
    // Turbulence's kinks, as in the fractal tests.
    CHECK(agreement >= 0.95);
  }
}

TEST_CASE("nodes whose kernel files include one another build into one program", "[pattern]") {
  // spot.cl includes value.cl and sparse_convolution.cl: each file goes into the program once.
  const std::vector<float> values = test::renderValues(
      32, 16,
      {"pattern.type=warp", "pattern.source.type=value", "pattern.displacement.type=fbm",
       "pattern.displacement.noise.type=spot", "pattern.dimensions=2"});
  CHECK(std::any_of(values.begin(), values.end(), [](float v) { return v != 0.0f; }));
}

TEST_CASE("composition errors name the node's path", "[pattern][job]") {
  const auto error = test::jobErrorOf;
  CHECK_THAT(error({"pattern.type=modulate", "pattern.function=\"cosine\""}),
             Contains("pattern.function") && Contains("radial-xz"));
  // A whole-image noise below the root (a field) names its keys by their paths too.
  CHECK_THAT(
      error({"pattern.type=warp", "pattern.source.type=\"spectral\"", "pattern.source.beta=9"}),
      Contains("pattern.source.beta"));
  CHECK_THAT(error({"pattern.type=warp", "pattern.strength=[1, 2, 3, 4, 5]"}),
             Contains("pattern.strength"));
  CHECK_THAT(error({"pattern.type=warp", "pattern.displacement.octaves=0"}),
             Contains("pattern.displacement.octaves"));
  CHECK_THAT(error({"pattern.type=warp", "pattern.noise.type=\"simplex\""}),
             Contains("pattern.noise") && Contains("[pattern.source]"));
}
