// SPDX-License-Identifier: Apache-2.0
// A frame source that fails after some frames, or renders slower, as a test asks.
#include "schedule/faulty_source.h"

#include <fmt/format.h>

#include <thread>

#include "cl/cl.h"
#include "noisefarm/error.h"

namespace noisefarm::detail {
namespace {

class FaultySource final : public FrameSource {
 public:
  FaultySource(std::unique_ptr<FrameSource> source, const Fault& fault)
      : source_(std::move(source)), fault_(fault) {}

  void submit(std::int64_t frame, FrameBuffer reuse) override {
    if (failing_) fail();
    // The frame after the last one delivered never starts: once the frames before it are
    // finished, finish() fails in its place.
    if (fault_.fail_after >= 0 && submitted_ >= fault_.fail_after) {
      failing_ = true;
      return;
    }
    source_->submit(frame, std::move(reuse));
    ++submitted_;
    ++in_flight_;
  }

  FrameBuffer finish() override {
    if (in_flight_ == 0) fail();
    --in_flight_;
    FrameBuffer image = source_->finish();
    if (fault_.slow > 1) {
      const FrameTimings& timings = source_->lastTimings();
      const double seconds = timings.kernel_seconds + timings.read_seconds;
      std::this_thread::sleep_for(std::chrono::duration<double>((fault_.slow - 1) * seconds));
    }
    return image;
  }

  const FrameTimings& lastTimings() const override { return source_->lastTimings(); }
  std::chrono::steady_clock::time_point firstLaunch() const override {
    return source_->firstLaunch();
  }

 private:
  [[noreturn]] void fail() const {
    throw ClError(CL_OUT_OF_RESOURCES, "NOISEFARM_FAULT",
                  fmt::format("injected failure after {} frames", fault_.fail_after));
  }

  std::unique_ptr<FrameSource> source_;
  Fault fault_;
  std::int64_t submitted_ = 0;  // frames passed to source_
  int in_flight_ = 0;           // of those, not yet finished
  bool failing_ = false;
};

}  // namespace

std::unique_ptr<FrameSource> withFaults(std::unique_ptr<FrameSource> source, const Fault& fault) {
  if (fault.fail_after < 0 && fault.slow <= 1) return source;
  return std::make_unique<FaultySource>(std::move(source), fault);
}

}  // namespace noisefarm::detail
