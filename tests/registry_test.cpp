// Properties every registered noise must have, in every dimension it supports.
#include <catch2/catch.hpp>

#include <cmath>

#include "noisefarm/noise_registry.h"
#include "support/test_device.h"

using namespace noisefarm;

namespace {

struct Case {
  const NoiseInfo* noise;
  int dimensions;
};

std::vector<Case> everyNoiseAndDimension() {
  std::vector<Case> cases;
  for (const NoiseInfo& noise : noiseRegistry()) {
    for (int dims : noise.dimensions) cases.push_back({&noise, dims});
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
    CHECK(noise.range_min < noise.range_max);
    CHECK(findNoise(noise.name) == &noise);
  }
  CHECK(findNoise("no-such-noise") == nullptr);
}

TEST_CASE("every noise is repeatable, seeded, bounded and finite", "[registry]") {
  for (const Case& c : everyNoiseAndDimension()) {
    const std::string name = c.noise->name;
    INFO(name << " " << c.dimensions << "D");
    const std::vector<double> points = test::randomPoints(20000, c.dimensions, -100.0, 100.0);
    const std::vector<float> first = test::sample(name, c.dimensions, points, 1);
    const std::vector<float> again = test::sample(name, c.dimensions, points, 1);
    CHECK(first == again);

    const std::vector<float> other = test::sample(name, c.dimensions, points, 2);
    std::size_t same = 0;
    for (std::size_t i = 0; i < first.size(); ++i) same += first[i] == other[i];
    CHECK(same < first.size() / 10);

    for (float v : first) {
      REQUIRE(v >= c.noise->range_min);
      REQUIRE(v <= c.noise->range_max);
    }

    // Far from the origin: nothing breaks at |x| ~ 1e6 or beyond int32.
    for (double scale : {1e6, 1e10}) {
      const std::vector<double> far = test::randomPoints(5000, c.dimensions, -scale, scale);
      for (float v : test::sample(name, c.dimensions, far, 3)) {
        REQUIRE(std::isfinite(v));
        REQUIRE(v >= c.noise->range_min);
        REQUIRE(v <= c.noise->range_max);
      }
    }
  }
}
