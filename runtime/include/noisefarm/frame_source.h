// SPDX-License-Identifier: Apache-2.0
// What the scheduler renders a device's frames with: FrameRenderer, or in tests a fake of chosen
// speed and failures, or a decorator of either (fault injection).
#pragma once

#include <chrono>
#include <cstdint>

#include "noisefarm/frame_buffer.h"

namespace noisefarm {

// Where the time of one frame went, from OpenCL profiling events.
struct FrameTimings {
  double kernel_seconds = 0;   // from evaluating the pattern to the end of shading
  double pattern_seconds = 0;  // evaluating the pattern alone (what noise libraries compare)
  double read_seconds = 0;
  // False where the driver gave no profiling info for the frame's commands (the seconds are 0):
  // the frame is rendered all the same, and whoever times it times it on the host.
  bool profiled = true;
};

// Frames rendered in two halves, so that a device renders one frame while the host takes the
// one before: submit() starts a frame and returns; finish() waits for the oldest frame
// submitted and returns it. At most two frames are in flight. Either half throws Error when the
// device fails; the frames in flight are lost with it.
class FrameSource {
 public:
  virtual ~FrameSource() = default;
  // `reuse`: an image this source returned before and its caller is done with, whose memory the
  // frame may be read into.
  virtual void submit(std::int64_t frame, FrameBuffer reuse) = 0;
  virtual FrameBuffer finish() = 0;
  virtual const FrameTimings& lastTimings() const = 0;  // the last finished frame's
  // When the first kernel was enqueued (for start-up measurements); epoch if none was.
  virtual std::chrono::steady_clock::time_point firstLaunch() const = 0;
};

}  // namespace noisefarm
