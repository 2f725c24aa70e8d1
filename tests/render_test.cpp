// SPDX-License-Identifier: Apache-2.0
// Rendering frames: repeatability, agreement with point sampling, and precision far from origin.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <memory>

#include "noisefarm/job.h"
#include "noisefarm/renderer.h"
#include "reference/perlin_improved_reference.h"
#include "support/test_device.h"

using namespace noisefarm;

namespace {

Job smallJob(std::vector<std::string> overrides) {
  overrides.insert(overrides.begin(), {"output.width=67", "output.height=45"});
  return parseJob(test::baseJobText(), "<test>", overrides);
}

bool sameBits(const FrameBuffer& a, const FrameBuffer& b) {
  return a.rgba.size() == b.rgba.size() &&
         std::memcmp(a.rgba.data(), b.rgba.data(), a.rgba.size() * sizeof(float)) == 0;
}

}  // namespace

TEST_CASE("the same job renders identical bits; another seed renders other pixels", "[render]") {
  const Job job = smallJob({});
  FrameRenderer renderer(test::testDevice(), job);
  const FrameBuffer first = renderer.render(5);
  CHECK(sameBits(first, renderer.render(5)));
  FrameRenderer fresh(test::testDevice(), job);
  CHECK(sameBits(first, fresh.render(5)));
  CHECK(!sameBits(first, renderer.render(6)));

  FrameRenderer reseeded(test::testDevice(), smallJob({"pattern.seed=2"}));
  CHECK(!sameBits(first, reseeded.render(5)));
}

TEST_CASE("a rendered pixel is the noise at the pixel's centre in noise space", "[render]") {
  const Job job = smallJob(
      {"pattern.offset=[3.25, -1.5, 0.75]", "pattern.velocity=[0.5, 0, 1]", "pattern.frequency=6"});
  const std::int64_t frame = 13;
  const FrameBuffer image = FrameRenderer(test::testDevice(), job).render(frame);
  const std::array<int, 512> table = reference::perlinPermutation(job.pattern.root.noise.seed);
  const double time = frame / job.output.fps;
  const double scale = job.pattern.frequency / job.output.width;
  double worst = 0;
  for (int py = 0; py < image.height; ++py) {
    for (int px = 0; px < image.width; ++px) {
      const double x = 3.25 + 0.5 * time + (px + 0.5 - 0.5 * image.width) * scale;
      const double y = -1.5 + (0.5 * image.height - py - 0.5) * scale;
      const double z = 0.75 + 1.0 * time;
      const double grey = (reference::perlinImproved(x, y, z, table) + 1.04) / 2.08;
      worst = std::max(worst, std::fabs(image.pixel(px, py)[0] - grey));
      REQUIRE(image.pixel(px, py)[3] == 1.0f);
    }
  }
  CHECK(worst <= 1e-5);
}

TEST_CASE("frames far from the origin keep full precision", "[render]") {
  // Improved Perlin noise repeats every 256 cells, so a frame 4000 periods away must match the
  // one at the origin. Computed naively in float32, |x| ~ 1e6 would leave only 1/16 cell steps.
  const Job near = smallJob({"pattern.offset=[0.3, 0.6, 0.1]"});
  const Job far = smallJob({"pattern.offset=[1024000.3, -1023999.4, 512000.1]"});
  const FrameBuffer a = FrameRenderer(test::testDevice(), near).render(1);
  const FrameBuffer b = FrameRenderer(test::testDevice(), far).render(1);
  double worst = 0;
  for (int py = 0; py < a.height; ++py) {
    for (int px = 0; px < a.width; ++px) {
      worst = std::max(worst, double(std::fabs(a.pixel(px, py)[0] - b.pixel(px, py)[0])));
    }
  }
  CHECK(worst <= 1e-5);
}

TEST_CASE("derivative channels hold the noise-space gradient of each pixel", "[render]") {
  const Job job = smallJob({"output.derivatives=true", "pattern.type=\"perlin-classic\"",
                            "pattern.dimensions=3", "pattern.offset=[2.5, 1.25, 0.5]"});
  const FrameBuffer image = FrameRenderer(test::testDevice(), job).render(0);
  REQUIRE(image.gradients.size() == image.rgba.size());
  std::vector<double> points;
  const double scale = job.pattern.frequency / job.output.width;
  for (int py = 0; py < image.height; ++py) {
    for (int px = 0; px < image.width; ++px) {
      points.insert(points.end(), {2.5 + (px + 0.5 - 0.5 * image.width) * scale,
                                   1.25 + (0.5 * image.height - py - 0.5) * scale, 0.5});
    }
  }
  std::vector<float> expected;
  test::sample("perlin-classic", 3, points, job.pattern.root.noise.seed, {}, &expected);
  double worst = 0;
  for (int py = 0; py < image.height; ++py) {
    for (int px = 0; px < image.width; ++px) {
      const float* g = image.gradient(px, py);
      for (int axis = 0; axis < 3; ++axis) {
        worst = std::max(worst,
                         double(std::fabs(g[axis] - expected[(py * image.width + px) * 3 + axis])));
      }
    }
  }
  CHECK(worst < 1e-4);
}

TEST_CASE("frames live in the device's host blocks, and a reused frame's memory is refilled",
          "[render]") {
  const Job job = smallJob({"output.derivatives=true"});
  FrameRenderer renderer(test::testDevice(), job, {.values = true});
  FrameBuffer first = renderer.render(3);
  for (const HostFloats* floats : {&first.rgba, &first.gradients, &first.values}) {
    CHECK(floats->owner() != nullptr);
  }
  const FrameBuffer copy = first;  // copies are the host's own memory
  CHECK(copy.rgba.owner() == nullptr);
  CHECK(sameBits(copy, first));

  // Frame 4 rendered into frame 3's memory is frame 4, every array of it.
  const void* block = first.rgba.keeper().get();
  renderer.submit(4, std::move(first));
  FrameBuffer reused = renderer.finish();
  CHECK(reused.rgba.keeper().get() == block);
  const FrameBuffer fresh = FrameRenderer(test::testDevice(), job, {.values = true}).render(4);
  CHECK(sameBits(reused, fresh));
  CHECK(std::ranges::equal(reused.gradients, fresh.gradients));
  CHECK(std::ranges::equal(reused.values, fresh.values));
  CHECK(!sameBits(reused, copy));

  // render() takes the caller's frame too: a library user's loop of renders allocates nothing.
  const FrameBuffer fifth = renderer.render(5, std::move(reused));
  CHECK(fifth.rgba.keeper().get() == block);
  CHECK(sameBits(fifth, FrameRenderer(test::testDevice(), job, {.values = true}).render(5)));
}

TEST_CASE("host float arrays: copies are deep, resizing keeps and zero-fills", "[render]") {
  HostFloats a(3, 2.0f);
  HostFloats b = a;
  b[0] = 5.0f;
  CHECK(a[0] == 2.0f);
  CHECK(!std::ranges::equal(a, b));
  a.resize(5);
  CHECK(a.size() == 5);
  CHECK(a[2] == 2.0f);
  CHECK(a[4] == 0.0f);
  const float* memory = a.data();
  a.resize(1);
  a.resize(5);  // within the capacity: the same memory, the regrown floats zero again
  CHECK(a.data() == memory);
  CHECK(a[1] == 0.0f);
  HostFloats moved = std::move(a);
  CHECK(a.empty());
  CHECK(moved.size() == 5);
}

TEST_CASE("a device's buffers count against its memory while they live, and no longer",
          "[render]") {
  // The test device again, told it has 24 MiB. A 1920x1080 renderer holds two frame slots of
  // values, 8 MiB each (its pixels live in host memory on a device that shades in place).
  const std::string id = test::testDevice().info().id;
  ::setenv("NOISEFARM_DEVICE_MEMORY_MIB", "24", 1);
  const Device device = openDevices(std::vector<std::string>{id}).front();
  ::unsetenv("NOISEFARM_DEVICE_MEMORY_MIB");
  if (!device.info().host_unified_memory) {
    WARN("device " << id << " does not shade in place: its pixels would not fit in 24 MiB");
    return;
  }
  const std::vector<std::string> size = {"output.width=1920", "output.height=1080"};
  const Job job = parseJob(test::baseJobText(), "<test>", size);
  auto first = std::make_unique<FrameRenderer>(device, job);
  CHECK_THROWS_WITH(FrameRenderer(device, job), Catch::Matchers::Contains("has 24 MiB of memory") &&
                                                    Catch::Matchers::Contains("a frame's values"));
  first.reset();  // its buffers are freed, so a renderer fits again
  CHECK_NOTHROW(FrameRenderer(device, job));
}
