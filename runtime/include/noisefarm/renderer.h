// SPDX-License-Identifier: Apache-2.0
// Renders frames of a job on one device and evaluates noises at given points.
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "noisefarm/device.h"
#include "noisefarm/frame_buffer.h"
#include "noisefarm/frame_source.h"
#include "noisefarm/job.h"
#include "noisefarm/pattern.h"
#include "noisefarm/span.h"

namespace noisefarm {

struct RenderOptions {
  bool values = false;  // also read back the pattern's values (FrameBuffer::values)
  // Render in bands of at most this many pixels (0: only as the device's allocation limit
  // requires). The result is identical; whole-image noises that need the whole frame at once
  // ignore it.
  std::size_t max_tile_pixels = 0;
  // Pixels a work-item renders where the pattern allows (1, 2, 4, 8 or 16; 0: the device's
  // DeviceInfo::lanes). The result is the same up to float rounding.
  int lanes = 0;
};

class FrameRenderer final : public FrameSource {
 public:
  // Builds (or takes from the device's cache) the job's program and prepares the frame's
  // buffers; throws Error before any rendering when the frame does not fit the device.
  FrameRenderer(Device device, const Job& job, RenderOptions options = {});
  ~FrameRenderer() override;
  FrameRenderer(const FrameRenderer&) = delete;
  FrameRenderer& operator=(const FrameRenderer&) = delete;

  // Renders `frame` and reads it back; blocks until done. `reuse`, a frame rendered before on
  // this device, is read into: a loop of `image = renderer.render(f, std::move(image))`
  // allocates and faults in no new memory (a fresh 1080p frame's 33 MB take 2.6-78 ms to).
  FrameBuffer render(std::int64_t frame, FrameBuffer reuse = {});

  // The same in two halves (FrameSource): submit() enqueues a frame's kernels and its
  // non-blocking read-back and returns; finish() waits for the oldest. Beyond two frames in
  // flight submit throws std::logic_error. `reuse` is read into (a fresh 1080p frame's 33 MB
  // cost more to fault in than to render).
  void submit(std::int64_t frame, FrameBuffer reuse) override;
  FrameBuffer finish() override;
  const FrameTimings& lastTimings() const override;
  std::chrono::steady_clock::time_point firstLaunch() const override;

  const Device& device() const;
  int lanes() const;  // pixels a work-item of the value pass renders (RenderOptions::lanes)

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Readies `device` to render `job` quickly in any later process (`noisefarm warm`, a farm
// node's first step): builds the programs the job's frames use and renders its first frame,
// nowhere, so that the driver compiles their kernels into its own cache (PoCL: ~/.cache/pocl),
// then stores the programs in noisefarm's program cache at once rather than at their second
// build. Processes warming on one machine at once take turns (a lock in noisefarm's cache
// folder): the first compiles, the others find its work. Returns the seconds it took.
double warmJob(const Device& device, const Job& job);

// The whole OpenCL C program a device builds to render `job` (its headers included), for
// reading what the generator made of a job.
std::string renderProgramSource(const Job& job);

// Evaluates `spec` at the points given as consecutive groups of spec.dimensions doubles; with
// `gradients`, also stores there the noise-space gradient of each (spec.dimensions floats a
// point). The host splits each coordinate into a lattice cell and a float fraction. Throws
// JobError for a whole-image noise, which has no values at single points.
std::vector<float> sampleNoise(const Device& device, const NoiseSpec& spec,
                               Span<const double> coordinates,
                               std::vector<float>* gradients = nullptr);

// The same for a pattern tree at `time` seconds (what nodes that animate their children
// read); a fractal with auto octaves has no pixel to follow here, so it is a JobError.
std::vector<float> samplePattern(const Device& device, const PatternNode& root,
                                 Span<const double> coordinates,
                                 std::vector<float>* gradients = nullptr, double time = 0.0);

}  // namespace noisefarm
