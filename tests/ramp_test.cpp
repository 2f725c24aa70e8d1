// SPDX-License-Identifier: Apache-2.0
// Colour ramps: pixels are the ramp at the value's place in the display range, linear or
// smooth between stops, hard steps at repeated positions; bad stops are job errors.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "noisefarm/error.h"
#include "noisefarm/job.h"
#include "noisefarm/material_registry.h"
#include "noisefarm/renderer.h"
#include "support/test_device.h"

using namespace noisefarm;
using Catch::Matchers::Contains;

namespace {

// Renders a 64 x 16 frame of fBm with `ramp` keys and checks every pixel against `expected`,
// the ramp written out for t in [0, 1].
template <class Expected>
void checkRamp(const std::vector<std::string>& ramp, Expected expected, double period = 0) {
  std::vector<std::string> overrides = {"pattern.type=fbm", "output.width=64", "output.height=16",
                                        "pattern.octaves=4"};
  overrides.insert(overrides.end(), ramp.begin(), ramp.end());
  const Job job = parseJob(test::baseJobText(), "<test>", overrides);
  FrameRenderer renderer(test::testDevice(), job, {.values = true});
  const FrameBuffer image = renderer.render(0);
  const Range display = job.pattern.root.displayRange(job.pattern.footprint(job.output));
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const double v = image.value(x, y);
      // Periodic: there and back every period, 1 - |2 fract(v / period) - 1|.
      const double t =
          period > 0
              ? 1 - std::fabs(2 * (v / period - std::floor(v / period)) - 1)
              : std::clamp((v - display.min) / (double{display.max} - display.min), 0.0, 1.0);
      const std::array<double, 4> want = expected(t);
      for (int c = 0; c < 4; ++c) REQUIRE(image.pixel(x, y)[c] == Approx(want[c]).margin(1e-5));
    }
  }
}

}  // namespace

TEST_CASE("a ramp colours the display range, linearly or smoothly", "[ramp]") {
  checkRamp({}, [](double t) { return std::array<double, 4>{t, t, t, 1}; });  // grey
  const std::string stops =
      "pattern.ramp_stops=[[0, 0, 0, 0, 1], [0.5, 1, 0.5, 0, 0.5], [1, 1, 1, 1, 0]]";
  checkRamp({"pattern.ramp=\"custom\"", stops}, [](double t) {
    if (t <= 0.5) return std::array<double, 4>{2 * t, t, 0, 1 - t};
    const double s = 2 * (t - 0.5);
    return std::array<double, 4>{1, 0.5 + 0.5 * s, s, 0.5 - 0.5 * s};
  });
  checkRamp({"pattern.ramp=\"custom\"", "pattern.ramp_stops=[[0, 0, 0, 0], [1, 1, 2, 4]]",
             "pattern.ramp_interpolation=\"smooth\""},
            [](double t) {
              const double s = t * t * (3 - 2 * t);
              return std::array<double, 4>{s, 2 * s, 4 * s, 1};
            });
  checkRamp(
      {"pattern.ramp_period=0.25"},
      [](double t) {
        return std::array<double, 4>{t, t, t, 1};
      },
      0.25);
  // Repeated positions: a hard step from black to white at 0.5.
  checkRamp({"pattern.ramp=\"custom\"",
             "pattern.ramp_stops=[[0, 0, 0, 0], [0.5, 0, 0, 0], [0.5, 1, 1, 1], [1, 1, 1, 1]]"},
            [](double t) {
              const double v = t >= 0.5 ? 1 : 0;
              return std::array<double, 4>{v, v, v, 1};
            });
}

TEST_CASE("bad ramp stops are job errors naming pattern.ramp_stops", "[ramp][job]") {
  auto error = [](const std::string& stops) {
    return test::jobErrorOf({"pattern.ramp=\"custom\"", "pattern.ramp_stops=" + stops});
  };
  CHECK_THAT(error("[[0, 0, 0, 0], [0.7, 1, 1, 1], [0.5, 1, 1, 1], [1, 1, 1, 1]]"),
             Contains("pattern.ramp_stops") && Contains("ascend"));
  CHECK_THAT(error("[[0.1, 0, 0, 0], [1, 1, 1, 1]]"), Contains("position 0"));
  CHECK_THAT(error("[[0, 0, 0], [1, 1, 1]]"), Contains("[position, r, g, b]"));
  CHECK_THAT(error("[[0, 0, 0, 0]]"), Contains("at least two"));
  CHECK_THAT(error("[[0, 0, 0, 0], [1, -1, 1, 1]]"), Contains("pattern.ramp_stops"));
}

TEST_CASE("a material's pattern defaults to its own ramp; a job's ramp wins", "[ramp][job]") {
  for (const MaterialInfo& material : materialRegistry()) {
    INFO(material.name);
    const std::vector<std::string> set = {"pattern.type=" + material.name};
    const Job job = parseJob(test::baseJobText(), "test", set);
    const Ramp own = makeRamp(material.ramp, {}, "linear", 0, {.prefix = "pattern."});
    REQUIRE(job.pattern.ramp.stops.size() == own.stops.size());
    CHECK(job.pattern.ramp.stops.back().rgba[0] == own.stops.back().rgba[0]);
    CHECK(job.canonical.find("ramp = \"" + material.ramp + "\"") != std::string::npos);
    const std::vector<std::string> grey = {"pattern.type=" + material.name, "pattern.ramp=grey"};
    CHECK(parseJob(test::baseJobText(), "test", grey).pattern.ramp.stops.size() == 2);
  }
}

TEST_CASE("a background shows through the ramp's alpha, top row to bottom row", "[ramp][job]") {
  // Clear sky (coverage 0: no cloud anywhere) is the clouds material's own gradient.
  const Job sky = parseJob(test::baseJobText(), "<test>",
                           std::vector<std::string>{"pattern.type=clouds", "pattern.coverage=0",
                                                    "output.width=8", "output.height=11"});
  const MaterialInfo& clouds = *findMaterial("clouds");
  const FrameBuffer image = FrameRenderer(test::testDevice(), sky).render(0);
  for (int y = 0; y < image.height; ++y) {
    const double v = y / 10.0;
    for (int c = 0; c < 3; ++c) {
      const double expected =
          (1 - v) * clouds.background.front()[c] + v * clouds.background.back()[c];
      REQUIRE(image.pixel(3, y)[c] == Approx(expected).margin(1e-6));
    }
    REQUIRE(image.pixel(3, y)[3] == 1.0f);
  }
  // A flat colour under the fire ramp: `over`, premultiplied.
  const Job fire = parseJob(test::baseJobText(), "<test>",
                            std::vector<std::string>{"pattern.type=fbm", "pattern.ramp=fire",
                                                     "pattern.background=[[0.2, 0.4, 0.6]]",
                                                     "output.width=16", "output.height=8"});
  FrameRenderer shaded(test::testDevice(), fire, {.values = true});
  const FrameBuffer over = shaded.render(0);
  const Job bare_job = parseJob(test::baseJobText(), "<test>",
                                std::vector<std::string>{"pattern.type=fbm", "pattern.ramp=fire",
                                                         "output.width=16", "output.height=8"});
  const FrameBuffer bare = FrameRenderer(test::testDevice(), bare_job).render(0);
  for (int y = 0; y < 8; ++y) {
    for (int x = 0; x < 16; ++x) {
      const float* a = bare.pixel(x, y);
      const float* b = over.pixel(x, y);
      for (int c = 0; c < 3; ++c) {
        REQUIRE(b[c] == Approx(a[c] + (1 - a[3]) * (0.2 * (c + 1))).margin(1e-6));
      }
      REQUIRE(b[3] == Approx(1.0).margin(1e-6));
    }
  }
  CHECK_THAT(test::jobErrorOf({"pattern.type=fbm", "pattern.background=[[1, 2]]"}),
             Contains("pattern.background") && Contains("[[r, g, b]]"));
}
