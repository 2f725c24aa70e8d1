// SPDX-License-Identifier: Apache-2.0
// The scheduler on its own, with fake frame sources of chosen speeds and failures (no OpenCL):
// its batch policy, every frame written exactly once whatever fails, failing devices' frames
// going to the others, errors, stops, two frames in flight and recycled frame memory. The same
// behaviour on real devices is sequence_test.cpp's, through the CLI.
#include <catch2/catch.hpp>

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <deque>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>
#include <vector>

#include "noisefarm/error.h"
#include "noisefarm/sequence.h"

using Catch::Matchers::Contains;
using noisefarm::Error;
using noisefarm::ExitCode;
using noisefarm::FrameBuffer;
using noisefarm::FrameSource;
using noisefarm::FrameTimings;
using noisefarm::SequenceDevice;
using noisefarm::SequenceOptions;
using noisefarm::SequenceStats;

namespace {

// What a fake saw, kept after the scheduler has closed it.
struct FakeLog {
  int most_in_flight = 0;
  std::size_t reused = 0;  // frames rendered into memory this source had returned before
  std::set<const float*> returned;
};

// A device that takes `seconds` a frame and, from its `fail_at`-th finished frame on (0-based;
// -1: never), fails. A frame's image is one pixel holding the frame number.
class FakeSource final : public FrameSource {
 public:
  FakeSource(double seconds, int fail_at, std::shared_ptr<FakeLog> log)
      : seconds_(seconds), fail_at_(fail_at), log_(std::move(log)) {}

  void submit(std::int64_t frame, FrameBuffer reuse) override {
    if (!reuse.rgba.empty() && log_->returned.count(reuse.rgba.data()) > 0) ++log_->reused;
    in_flight_.push_back({frame, std::move(reuse)});
    log_->most_in_flight = std::max(log_->most_in_flight, static_cast<int>(in_flight_.size()));
    if (first_launch_ == std::chrono::steady_clock::time_point{}) {
      first_launch_ = std::chrono::steady_clock::now();
    }
  }

  FrameBuffer finish() override {
    if (in_flight_.empty()) throw std::logic_error("finish() with no frame in flight");
    std::this_thread::sleep_for(std::chrono::duration<double>(seconds_));
    if (fail_at_ >= 0 && finished_ >= fail_at_) {
      throw Error(fmt::format("fake device failed at its frame {}", finished_),
                  ExitCode::kRenderFailure);
    }
    auto [frame, image] = std::move(in_flight_.front());
    in_flight_.pop_front();
    ++finished_;
    image.width = image.height = image.pitch = 1;
    if (image.rgba.size() != 4) image.rgba = noisefarm::HostFloats(4);
    std::fill(image.rgba.begin(), image.rgba.end(), static_cast<float>(frame));
    log_->returned.insert(image.rgba.data());
    timings_.kernel_seconds = seconds_;
    return std::move(image);
  }

  const FrameTimings& lastTimings() const override { return timings_; }
  std::chrono::steady_clock::time_point firstLaunch() const override { return first_launch_; }

 private:
  double seconds_;
  int fail_at_;
  int finished_ = 0;
  std::shared_ptr<FakeLog> log_;
  std::deque<std::pair<std::int64_t, FrameBuffer>> in_flight_;
  FrameTimings timings_;
  std::chrono::steady_clock::time_point first_launch_{};
};

struct FakeDevice {
  double seconds = 0.001;
  int fail_at = -1;
  bool fails_to_open = false;
};

// A sequence over fakes, recording what was written and said.
class FakeSequence {
 public:
  explicit FakeSequence(std::vector<FakeDevice> fakes) {
    for (std::size_t i = 0; i < fakes.size(); ++i) {
      auto log = std::make_shared<FakeLog>();
      logs.push_back(log);
      const FakeDevice fake = fakes[i];
      devices.push_back({fmt::format("fake:{}", i), [fake, log]() -> std::unique_ptr<FrameSource> {
                           if (fake.fails_to_open) {
                             throw Error("the fake cannot build its program",
                                         ExitCode::kRenderFailure);
                           }
                           return std::make_unique<FakeSource>(fake.seconds, fake.fail_at, log);
                         }});
    }
    options.writers = 2;
    options.write = [this](std::int64_t frame, const FrameBuffer& image) {
      std::lock_guard lock(mutex);
      ++written[frame];
      if (image.rgba[0] != static_cast<float>(frame)) wrong_pixels.push_back(frame);
    };
    options.warn = [this](const std::string& message) { warnings.push_back(message); };
  }

  SequenceStats run(std::int64_t count) {
    std::vector<std::int64_t> frames;
    for (std::int64_t frame = 1; frame <= count; ++frame) frames.push_back(frame);
    return noisefarm::renderFrames(devices, frames, options);
  }

  // Every frame of 1..count written exactly once, with its own pixels.
  void checkEveryFrameOnce(std::int64_t count) const {
    CHECK(static_cast<std::int64_t>(written.size()) == count);
    for (const auto& [frame, times] : written) {
      INFO("frame " << frame);
      CHECK(times == 1);
      CHECK(frame >= 1);
      CHECK(frame <= count);
    }
    CHECK(wrong_pixels.empty());
  }

  std::vector<SequenceDevice> devices;
  std::vector<std::shared_ptr<FakeLog>> logs;
  SequenceOptions options;
  std::mutex mutex;
  std::map<std::int64_t, int> written;
  std::vector<std::int64_t> wrong_pixels;
  std::vector<std::string> warnings;
};

}  // namespace

TEST_CASE("the batch policy: a quarter of a device's fair share by speed, one until measured",
          "[scheduler]") {
  using noisefarm::batchSize;
  // Not every device measured yet: one frame, whoever asks.
  CHECK(batchSize(0.0, std::vector<double>{0.0, 1.0}, 100) == 1);
  CHECK(batchSize(1.0, std::vector<double>{1.0, 0.0}, 100) == 1);
  // Two devices of one speed: half of 100 each, a quarter of that.
  CHECK(batchSize(1.0, std::vector<double>{1.0, 1.0}, 100) == 12);
  // One three times faster: its share is 3/4, the other's 1/4.
  CHECK(batchSize(1.0, std::vector<double>{1.0, 3.0}, 100) == 18);
  CHECK(batchSize(3.0, std::vector<double>{1.0, 3.0}, 100) == 6);
  // Alone, a quarter of what is left; batches shrink towards the end, never below one.
  CHECK(batchSize(2.0, std::vector<double>{2.0}, 40) == 10);
  CHECK(batchSize(2.0, std::vector<double>{2.0}, 7) == 1);
  CHECK(batchSize(1.0, std::vector<double>{1.0, 1.0}, 1) == 1);
  CHECK(batchSize(1.0, std::vector<double>{1.0, 1.0}, 0) == 1);
}

TEST_CASE("fake devices share a sequence by speed, each frame written once", "[scheduler]") {
  FakeSequence sequence({{.seconds = 0.0005}, {.seconds = 0.004}});
  const SequenceStats stats = sequence.run(80);
  sequence.checkEveryFrameOnce(80);
  REQUIRE(stats.devices.size() == 2);
  CHECK(stats.devices[0].id == "fake:0");
  CHECK(stats.devices[0].frames + stats.devices[1].frames == 80);
  CHECK(stats.devices[0].frames > stats.devices[1].frames);
  CHECK_FALSE(stats.stopped);
  CHECK(sequence.warnings.empty());
  // Never more than two frames in flight, and two on the fast device, which takes batches of
  // several frames: it renders one while the one before is handed on.
  for (const auto& log : sequence.logs) CHECK(log->most_in_flight <= 2);
  CHECK(sequence.logs[0]->most_in_flight == 2);
  // Written frames' memory comes back to the source that rendered them.
  CHECK(sequence.logs[0]->reused > 0);
}

TEST_CASE("a fake device that fails mid-sequence leaves; the others render its frames",
          "[scheduler]") {
  // The slower one renders its first frame while the failing one takes frames one at a time
  // (batches stay single frames until every device is measured), so the failing one reaches
  // its fourth.
  FakeSequence sequence({{.seconds = 0.004}, {.seconds = 0.0005, .fail_at = 3}});
  const SequenceStats stats = sequence.run(40);
  sequence.checkEveryFrameOnce(40);
  CHECK(stats.devices[1].frames == 3);
  CHECK(stats.devices[0].frames == 37);
  CHECK_THAT(stats.devices[1].failure, Contains("fake device failed at its frame 3"));
  CHECK(stats.devices[0].failure.empty());
  REQUIRE(sequence.warnings.size() == 1);
  CHECK_THAT(sequence.warnings[0],
             Contains("device fake:1 failed and left the job; its frames go to the others"));
}

TEST_CASE("a fake device that cannot open leaves before any frame", "[scheduler]") {
  FakeSequence sequence({{.fails_to_open = true}, {.seconds = 0.0005}});
  const SequenceStats stats = sequence.run(10);
  sequence.checkEveryFrameOnce(10);
  CHECK(stats.devices[0].frames == 0);
  CHECK(stats.devices[1].frames == 10);
  CHECK_THAT(stats.devices[0].failure, Contains("the fake cannot build its program"));
  REQUIRE(sequence.warnings.size() == 1);
  CHECK_THAT(sequence.warnings[0], Contains("device fake:0 cannot render this job and leaves it"));
}

TEST_CASE("when no fake device can open, the first one's error is the sequence's", "[scheduler]") {
  FakeSequence sequence({{.fails_to_open = true}, {.fails_to_open = true}});
  CHECK_THROWS_WITH(sequence.run(5), Contains("the fake cannot build its program"));
  CHECK(sequence.written.empty());
}

TEST_CASE("when every fake device fails, the sequence fails with exit code 1 and each reason",
          "[scheduler]") {
  FakeSequence sequence({{.seconds = 0.0005, .fail_at = 2}, {.seconds = 0.0005, .fail_at = 0}});
  try {
    sequence.run(20);
    FAIL("renderFrames returned");
  } catch (const Error& error) {
    CHECK(error.exitCode() == ExitCode::kRenderFailure);
    CHECK_THAT(error.what(), Contains("every device failed, 18 frames not rendered"));
    CHECK_THAT(error.what(), Contains("device fake:0: fake device failed at its frame 2"));
    CHECK_THAT(error.what(), Contains("device fake:1: fake device failed at its frame 0"));
  }
  // What was rendered before was written, once each.
  CHECK(sequence.written.size() == 2);
}

TEST_CASE("a writer's exception stops the sequence and is rethrown", "[scheduler]") {
  FakeSequence sequence({{.seconds = 0.0005}, {.seconds = 0.0005}});
  sequence.options.write = [](std::int64_t frame, const FrameBuffer&) {
    if (frame == 5) throw noisefarm::IoError("out/frame.0005.exr", "No space left on device");
  };
  CHECK_THROWS_AS(sequence.run(200), noisefarm::IoError);
}

TEST_CASE("a stop ends the sequence; what was rendered is written", "[scheduler]") {
  FakeSequence sequence({{.seconds = 0.001}, {.seconds = 0.001}});
  std::atomic<int> done{0};
  sequence.options.done = [&](const noisefarm::FrameDone&) { ++done; };
  sequence.options.stop = [&] { return done >= 6; };
  const SequenceStats stats = sequence.run(100);
  CHECK(stats.stopped);
  const std::size_t rendered = stats.devices[0].frames + stats.devices[1].frames;
  CHECK(rendered >= 6);
  CHECK(rendered < 100);
  CHECK(sequence.written.size() == rendered);
  for (const auto& [frame, times] : sequence.written) CHECK(times == 1);
}
