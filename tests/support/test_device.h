// SPDX-License-Identifier: Apache-2.0
// The device tests run kernels on, and small helpers for running them.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "noisefarm/device.h"
#include "noisefarm/pattern.h"

namespace noisefarm::test {

void setTestDeviceId(const std::string& id);

// Opened on first use, once per test process. Also chosen by $NOISEFARM_TEST_DEVICE.
const Device& testDevice();

// Evaluates `name` at `points` (groups of `dimensions` coordinates) on the test device, with
// parameters as `sample --param` takes them; with `gradients`, also the analytic gradients.
std::vector<float> sample(const std::string& name, int dimensions,
                          const std::vector<double>& points, std::uint32_t seed = 0,
                          const std::map<std::string, std::string>& params = {},
                          std::vector<float>* gradients = nullptr);

// The largest error of the analytic gradient of `name` at `points` against central differences
// of its values with `step`, relative to max(1, |gradient component|).
double gradientError(const std::string& name, int dimensions, const std::vector<double>& points,
                     std::uint32_t seed, const std::map<std::string, std::string>& params,
                     double step);

// The job the helpers below override: improved Perlin noise, 3D, drifting (what the built-in
// default job was before it became fire; tests override its type freely).
std::string_view baseJobText();

// Frame `frame` of the base job with `overrides` ("pattern.type=integral", ...),
// rendered at width x height on the test device: the pattern's values, rows top to bottom.
std::vector<float> renderValues(int width, int height, const std::vector<std::string>& overrides,
                                std::int64_t frame = 0);

// The pattern of the base job with `overrides`.
PatternNode patternOf(const std::vector<std::string>& overrides);

// The fraction of `points` (3D) and axes where the pattern's analytic gradient agrees with
// central differences of step `step` within `tolerance` times max(1, |gradient|).
double gradientAgreement(const PatternNode& pattern, const std::vector<double>& points, double step,
                         double tolerance);

// The message of the JobError (exit code 2) that parsing the base job with `overrides`
// throws; empty when it parses.
std::string jobErrorOf(const std::vector<std::string>& overrides);

// `count` points with coordinates uniform in [lo, hi), from a fixed-seed generator.
std::vector<double> randomPoints(std::size_t count, int dimensions, double lo, double hi,
                                 unsigned seed = 12345);

}  // namespace noisefarm::test
