// SPDX-License-Identifier: Apache-2.0
// The device tests run on.
#include "support/test_device.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <random>

#include <fmt/format.h>

#include "noisefarm/error.h"
#include "noisefarm/job.h"
#include "noisefarm/renderer.h"

namespace noisefarm::test {
namespace {

std::string& requestedId() {
  static std::string id;
  return id;
}

}  // namespace

void setTestDeviceId(const std::string& id) { requestedId() = id; }

const Device& testDevice() {
  static const Device device = [] {
    std::string id = requestedId();
    if (id.empty()) {
      if (const char* env = std::getenv("NOISEFARM_TEST_DEVICE")) id = env;
    }
    std::vector<std::string> ids;
    if (!id.empty()) ids.push_back(id);
    return openDevices(ids).front();
  }();
  return device;
}

std::vector<float> sample(const std::string& name, int dimensions,
                          const std::vector<double>& points, std::uint32_t seed,
                          const std::map<std::string, std::string>& params,
                          std::vector<float>* gradients) {
  return sampleNoise(testDevice(), parseNoiseSpec(name, dimensions, seed, params), points,
                     gradients);
}

double gradientError(const std::string& name, int dimensions, const std::vector<double>& points,
                     std::uint32_t seed, const std::map<std::string, std::string>& params,
                     double step) {
  std::vector<float> gradients;
  sample(name, dimensions, points, seed, params, &gradients);
  double worst = 0;
  for (int axis = 0; axis < dimensions; ++axis) {
    std::vector<double> ahead = points, behind = points;
    for (std::size_t i = axis; i < points.size(); i += dimensions) {
      ahead[i] += step;
      behind[i] -= step;
    }
    const std::vector<float> a = sample(name, dimensions, ahead, seed, params);
    const std::vector<float> b = sample(name, dimensions, behind, seed, params);
    for (std::size_t i = 0; i < a.size(); ++i) {
      const double difference = (double(a[i]) - b[i]) / (2 * step);
      const double analytic = gradients[i * dimensions + axis];
      worst =
          std::max(worst, std::fabs(analytic - difference) / std::max(1.0, std::fabs(analytic)));
    }
  }
  return worst;
}

std::string_view baseJobText() {
  return "[output]\nwidth = 960\nheight = 540\nframes = \"1-48\"\n"
         "[pattern]\ntype = \"perlin-improved\"\nseed = 1\nfrequency = 4.0\n"
         "velocity = [0.25, 0.0, 0.5]\n";
}

std::vector<float> renderValues(int width, int height, const std::vector<std::string>& overrides,
                                std::int64_t frame) {
  std::vector<std::string> all = {fmt::format("output.width={}", width),
                                  fmt::format("output.height={}", height)};
  all.insert(all.end(), overrides.begin(), overrides.end());
  const Job job = parseJob(baseJobText(), "<test>", all);
  FrameRenderer renderer(testDevice(), job, {.values = true});
  const FrameBuffer image = renderer.render(frame);
  std::vector<float> values;
  values.reserve(static_cast<std::size_t>(width) * height);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) values.push_back(image.value(x, y));
  }
  return values;
}

PatternNode patternOf(const std::vector<std::string>& overrides) {
  return parseJob(baseJobText(), "<test>", overrides).pattern.root;
}

double gradientAgreement(const PatternNode& pattern, const std::vector<double>& points, double step,
                         double tolerance) {
  std::vector<float> gradients;
  samplePattern(testDevice(), pattern, points, &gradients);
  std::size_t good = 0;
  for (int axis = 0; axis < 3; ++axis) {
    std::vector<double> ahead = points, behind = points;
    for (std::size_t i = axis; i < points.size(); i += 3) {
      ahead[i] += step;
      behind[i] -= step;
    }
    const std::vector<float> a = samplePattern(testDevice(), pattern, ahead);
    const std::vector<float> b = samplePattern(testDevice(), pattern, behind);
    for (std::size_t i = 0; i < a.size(); ++i) {
      const double difference = (double(a[i]) - b[i]) / (2 * step);
      const double analytic = gradients[i * 3 + axis];
      good += std::fabs(difference - analytic) <= tolerance * std::max(1.0, std::fabs(analytic));
    }
  }
  return static_cast<double>(good) / static_cast<double>(points.size());
}

std::string jobErrorOf(const std::vector<std::string>& overrides) {
  try {
    parseJob(baseJobText(), "<test>", overrides);
  } catch (const JobError& error) {
    if (error.exitCode() != ExitCode::kBadInput) return "a JobError without exit code 2";
    return error.what();
  }
  return "";
}

std::vector<double> randomPoints(std::size_t count, int dimensions, double lo, double hi,
                                 unsigned seed) {
  std::mt19937_64 generator(seed);
  std::uniform_real_distribution<double> uniform(lo, hi);
  std::vector<double> points(count * static_cast<std::size_t>(dimensions));
  for (double& x : points) x = uniform(generator);
  return points;
}

}  // namespace noisefarm::test
