// SPDX-License-Identifier: Apache-2.0
// Rendering a job's frames on several devices at once: one shared queue of frames handed out in
// batches sized to each device's measured speed, and a bounded pool of writer threads, so the
// devices render while earlier frames are encoded and written. A device that fails leaves the
// job; its unfinished frames go back to the queue for the others.
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "noisefarm/device.h"
#include "noisefarm/frame_buffer.h"
#include "noisefarm/frame_source.h"
#include "noisefarm/job.h"
#include "noisefarm/renderer.h"
#include "noisefarm/span.h"

namespace noisefarm {

struct DeviceStats {
  std::string id;
  std::size_t frames = 0;
  double busy_seconds = 0;    // rendering (kernels, read-back and waiting on them)
  double kernel_seconds = 0;  // from profiling events (0 where the driver gives none)
  double read_seconds = 0;
  double idle_seconds = 0;  // waiting for work or for the writers to take a frame
  std::string failure;      // why it left the job; empty if it did not
};

struct SequenceStats {
  std::vector<DeviceStats> devices;
  bool stopped = false;      // SequenceOptions::stop ended it before every frame was rendered
  double write_seconds = 0;  // encoding and writing, summed over the writer threads
  double wall_seconds = 0;
  // When the first kernel was enqueued, on any device (for start-up measurements).
  std::chrono::steady_clock::time_point first_launch{};
  // What the written frames could not hold (RenderSession::outOfRange, for statsJson).
  OutOfRange out_of_range;

  std::size_t frames() const;  // rendered, on every device
};

// A frame that has been written: which device rendered it and how long it took end to end.
struct FrameDone {
  std::int64_t frame;
  std::string device;
  double seconds;
};

struct SequenceOptions {
  RenderOptions render;
  int writers = 0;  // writer threads; 0: one per hardware thread, at most 8
  // Called on a writer thread for each frame, concurrently and in any order: encode and write
  // it. Its exceptions stop the sequence and are rethrown by renderSequence.
  std::function<void(std::int64_t frame, const FrameBuffer& image)> write;
  // Called after `write`, one call at a time (progress).
  std::function<void(const FrameDone&)> done;
  // Called when a device leaves the job, one call at a time.
  std::function<void(const std::string& message)> warn;
  // Polled before each frame: once true, devices render no more frames, and the frames already
  // rendered are written (a signal's clean stop).
  std::function<bool()> stop;
};

// Renders `frames` of `job` on `devices` and writes each exactly once. Each device's program
// and buffers are prepared before any frame is rendered; devices that cannot render the job
// leave it then, and when none can, that is the error. Throws the first writer's exception,
// or Error (exit code 1) when every device has failed; frames written before stay valid.
//
// Fault injection for tests: NOISEFARM_FAULT="ID:fail-after=N" makes device ID throw a
// CL_OUT_OF_RESOURCES error on its (N+1)th frame; "ID:slow=F" makes it F times slower (it
// sleeps F - 1 times each frame's render time); "ID:fail-at=build|allocate|enqueue|map|read"
// fails that OpenCL call ("profile": the driver gives no timings, and the frame is rendered all
// the same); several faults are separated by commas (runtime/cl/fault_injection.h).
SequenceStats renderSequence(Span<const Device> devices, const Job& job,
                             Span<const std::int64_t> frames, const SequenceOptions& options);

// A device as the scheduler sees it: its id (for stats and messages) and how to open its
// frame source, which may throw Error: the device then leaves the job before any frame.
struct SequenceDevice {
  std::string id;
  std::function<std::unique_ptr<FrameSource>()> open;
};

// What renderSequence does once it knows how to open each device's FrameRenderer, for any frame
// sources (tests run it with fakes of chosen speeds and failures). The sources are opened one
// after another before any frame; each is then driven by a thread of its own, two frames in
// flight, and closed before this returns.
SequenceStats renderFrames(Span<const SequenceDevice> devices, Span<const std::int64_t> frames,
                           const SequenceOptions& options);

// The scheduler's batch policy: the frames a device takes next, from its measured seconds a
// frame and those of every device still rendering (itself among them; 0: not measured yet), with
// `remaining` frames not yet taken. A quarter of its fair share by speed, so that batches shrink
// towards the end and no device holds a long batch while another idles; at least one, and one
// until every device has been measured.
std::size_t batchSize(double seconds_per_frame, Span<const double> working, std::size_t remaining);

// The most host memory, in bytes, a sequence of `job` holds on `devices` devices: the frames in
// flight and queued for the writers (however long the sequence: the queue is bounded) and the
// writers' encoding buffers. For refusing, before any frame, a job the machine cannot hold.
std::uint64_t sequenceHostBytes(const Job& job, const SequenceOptions& options,
                                std::size_t devices);

// The writer threads renderSequence starts with `options`.
int writerCount(const SequenceOptions& options);

// The stats as JSON: per device its frames and seconds, the writers' seconds, the wall time.
std::string statsJson(const SequenceStats& stats);

}  // namespace noisefarm
