// SPDX-License-Identifier: Apache-2.0
// One render of a job's frames to its files, as `noisefarm render` and the Python module run it:
// the frames planned (what a killed run left of them removed; with resume, those already written
// whole skipped), each rendered frame written, and the sequence's previews made at the end.
#pragma once

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "noisefarm/frame_buffer.h"
#include "noisefarm/job.h"
#include "noisefarm/sequence.h"
#include "noisefarm/span.h"

namespace noisefarm {
namespace detail {
class FrameLock;
}

struct SessionOptions {
  bool files = true;    // false: render and read back only (measuring); nothing is touched
  bool csv = false;     // also each frame's values as text beside it (RenderOptions::values)
  bool resume = false;  // skip frames already written whole by this job
  // The session renders only part of the job's frames (a farm's chunk), so the previews of the
  // whole sequence are a later task's (`noisefarm preview`).
  bool partial = false;
  // What the session has to say: a frame found damaged and rendered again, ffmpeg missing.
  std::function<void(const std::string& message)> warn;
  // Called with each preview file written.
  std::function<void(const std::filesystem::path& path)> previewed;
};

class RenderSession {
 public:
  // Plans `frames` (some of `job`'s): removes what a killed run left of writing their files and,
  // with options.resume, leaves out those already written whole by this job.
  RenderSession(const Job& job, Span<const std::int64_t> frames, SessionOptions options);
  ~RenderSession();  // releases the frames claimed
  RenderSession(const RenderSession&) = delete;
  RenderSession& operator=(const RenderSession&) = delete;

  const std::vector<std::int64_t>& frames() const { return frames_; }  // to render, in order
  std::size_t skipped() const { return skipped_; }             // already written whole (resume)
  std::size_t staleRemoved() const { return stale_removed_; }  // a killed run's temporaries
  // What the frames written so far could not hold (clamped values, NaNs), summed.
  OutOfRange outOfRange() const { return {clamped_.load(), not_a_number_.load()}; }

  // With files, makes the output folder and claims the frames to render from any other run, on
  // this host or another sharing the folder, until the session ends: a second run of the same
  // frames is refused (Error, exit code 3) while the first lives, so that neither writes over
  // the other's frames. Called once every other refusal has passed (devices, memory), so that a
  // refused job makes no folder.
  void claimFrames();

  // SequenceOptions for rendering the session's frames: its render options and, with files,
  // write() as what writes each frame. The session must outlive them.
  SequenceOptions sequenceOptions() const;

  // Writes frame `frame`'s files (after claimFrames): the EXR, the CSV when asked, and the PNG
  // preview of the job's first frame; warns of what the EXR could not hold. Called from the
  // writer threads, concurrently.
  void write(std::int64_t frame, const FrameBuffer& image) const;

  // The sequence's MP4 and GIF previews, unless partial; stops, leaving no file, once `stopped`
  // turns true.
  void finish(const std::function<bool()>& stopped) const;

 private:
  const Job& job_;
  SessionOptions options_;
  std::vector<std::int64_t> frames_;
  std::size_t skipped_ = 0;
  std::size_t stale_removed_ = 0;
  std::unique_ptr<detail::FrameLock> lock_;
  mutable std::atomic<std::uint64_t> clamped_ = 0;
  mutable std::atomic<std::uint64_t> not_a_number_ = 0;
};

// Writes the job's MP4 and GIF previews (those it asks for, of 2 frames or more) from its EXR
// files in frame order, telling `options.previewed` of each; without ffmpeg, says so through
// `options.warn` and writes none. Stops, leaving no file, once `stopped` turns true.
void writeVideoPreviews(const Job& job, const SessionOptions& options,
                        const std::function<bool()>& stopped);

// Refuses, before any frame, a sequence of `job` whose frames in flight on `devices` devices
// need more host memory than `limit_mib` (0: what the kernel and the cgroup say is available).
// Throws JobError naming the limit.
void checkHostMemory(const Job& job, const SequenceOptions& sequence, std::size_t devices,
                     std::uint64_t limit_mib);

}  // namespace noisefarm
