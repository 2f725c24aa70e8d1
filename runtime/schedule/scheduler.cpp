// SPDX-License-Identifier: Apache-2.0
// The multi-device frame scheduler and the writer pool behind it, over any frame sources.
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <deque>
#include <exception>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <thread>

#include "noisefarm/error.h"
#include "noisefarm/sequence.h"

namespace noisefarm {
namespace {

using Clock = std::chrono::steady_clock;

double secondsBetween(Clock::time_point start, Clock::time_point end) {
  return std::chrono::duration<double>(end - start).count();
}

// The frames not yet rendered, handed out in batches. A frame taken is "in flight" until it is
// finished or given back, and a device finds no more work only when none is left anywhere:
// frames a failing device gives back go to whoever asks next.
class FrameQueue {
 public:
  explicit FrameQueue(std::span<const std::int64_t> frames)
      : frames_(frames.begin(), frames.end()) {}

  // Up to `count` frames; empty when the sequence is done or stopped.
  std::vector<std::int64_t> take(std::size_t count) {
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [&] { return stopped_ || !frames_.empty() || in_flight_ == 0; });
    std::vector<std::int64_t> batch;
    if (stopped_) return batch;
    while (!frames_.empty() && batch.size() < count) {
      batch.push_back(frames_.front());
      frames_.pop_front();
    }
    in_flight_ += batch.size();
    return batch;
  }

  void finished() {
    std::lock_guard lock(mutex_);
    --in_flight_;
    changed_.notify_all();
  }

  void giveBack(std::span<const std::int64_t> frames) {
    std::lock_guard lock(mutex_);
    frames_.insert(frames_.begin(), frames.begin(), frames.end());
    in_flight_ -= frames.size();
    changed_.notify_all();
  }

  void stop() {
    std::lock_guard lock(mutex_);
    stopped_ = true;
    changed_.notify_all();
  }

  std::size_t remaining() {
    std::lock_guard lock(mutex_);
    return frames_.size();
  }

 private:
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<std::int64_t> frames_;
  std::size_t in_flight_ = 0;
  bool stopped_ = false;
};

struct RenderedFrame {
  std::int64_t frame;
  FrameBuffer image;
  std::size_t device;  // its index
  Clock::time_point started;
};

// Rendered frames waiting for a writer. Bounded, so memory stays bounded however long the
// sequence: a device waits here when the writers fall behind.
class WriteQueue {
 public:
  explicit WriteQueue(std::size_t capacity) : capacity_(capacity) {}

  // False when the queue was closed before there was room.
  bool push(RenderedFrame frame) {
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [&] { return closed_ || items_.size() < capacity_; });
    if (closed_) return false;
    items_.push_back(std::move(frame));
    changed_.notify_all();
    return true;
  }

  // The next frame, or nothing once closed and drained (or aborted).
  std::optional<RenderedFrame> pop() {
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [&] { return aborted_ || closed_ || !items_.empty(); });
    if (aborted_ || items_.empty()) return std::nullopt;
    RenderedFrame frame = std::move(items_.front());
    items_.pop_front();
    changed_.notify_all();
    return frame;
  }

  void close() {
    std::lock_guard lock(mutex_);
    closed_ = true;
    changed_.notify_all();
  }

  void abort() {
    std::lock_guard lock(mutex_);
    closed_ = aborted_ = true;
    changed_.notify_all();
  }

 private:
  std::size_t capacity_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<RenderedFrame> items_;
  bool closed_ = false;
  bool aborted_ = false;
};

class Scheduler {
 public:
  Scheduler(std::span<const SequenceDevice> devices, std::span<const std::int64_t> frames,
            const SequenceOptions& options)
      : devices_(devices),
        options_(options),
        queue_(frames),
        writes_(2 * devices.size() + static_cast<std::size_t>(writerCount(options))) {
    stats_.devices.resize(devices_.size());
    seconds_per_frame_.assign(devices_.size(), 0.0);
    spare_.resize(devices_.size());
    for (std::size_t i = 0; i < devices_.size(); ++i) stats_.devices[i].id = devices_[i].id;
  }

  SequenceStats run() {
    const Clock::time_point start = Clock::now();
    // Programs and buffers first, one device after another: a device that cannot render the
    // job (a failed build, a frame it cannot hold) leaves before any frame is rendered, and
    // when none can, the first reason is the job's error.
    std::exception_ptr first_error;
    for (std::size_t i = 0; i < devices_.size(); ++i) {
      try {
        sources_.push_back(devices_[i].open());
      } catch (const Error& error) {
        sources_.push_back(nullptr);
        if (!first_error) first_error = std::current_exception();
        stats_.devices[i].failure = error.what();
      }
    }
    if (std::none_of(sources_.begin(), sources_.end(),
                     [](const auto& source) { return source != nullptr; })) {
      std::rethrow_exception(first_error);
    }
    for (std::size_t i = 0; i < devices_.size(); ++i) {
      if (!sources_[i] && options_.warn) {
        options_.warn(fmt::format("device {} cannot render this job and leaves it: {}",
                                  devices_[i].id, stats_.devices[i].failure));
      }
    }
    working_ = static_cast<std::size_t>(std::count_if(
        sources_.begin(), sources_.end(), [](const auto& source) { return source != nullptr; }));
    std::vector<std::thread> writers;
    writers.reserve(static_cast<std::size_t>(writerCount(options_)));
    for (int i = 0; i < writerCount(options_); ++i) writers.emplace_back([this] { writeFrames(); });
    std::vector<std::thread> workers;
    for (std::size_t i = 0; i < devices_.size(); ++i) {
      if (sources_[i]) workers.emplace_back([this, i] { renderFrames(i); });
    }
    for (std::thread& worker : workers) worker.join();
    writes_.close();
    for (std::thread& writer : writers) writer.join();
    stats_.wall_seconds = secondsBetween(start, Clock::now());
    for (const auto& source : sources_) {
      if (!source || source->firstLaunch() == Clock::time_point{}) continue;
      if (stats_.first_launch == Clock::time_point{} ||
          source->firstLaunch() < stats_.first_launch) {
        stats_.first_launch = source->firstLaunch();
      }
    }
    if (error_) std::rethrow_exception(error_);
    stats_.stopped = options_.stop && options_.stop() && queue_.remaining() > 0;
    if (queue_.remaining() > 0 && !stats_.stopped) {
      std::string reasons;
      for (const DeviceStats& device : stats_.devices) {
        reasons += fmt::format("\n  device {}: {}", device.id, device.failure);
      }
      throw Error(fmt::format("every device failed, {} frames not rendered:{}", queue_.remaining(),
                              reasons),
                  ExitCode::kRenderFailure);
    }
    return stats_;
  }

 private:
  // A written frame's image for device `device` to read its next frame into, if any.
  FrameBuffer recycled(std::size_t device) {
    std::lock_guard lock(mutex_);
    if (spare_[device].empty()) return {};
    FrameBuffer image = std::move(spare_[device].back());
    spare_[device].pop_back();
    return image;
  }

  // batchSize() for device `device`, from the speeds measured so far.
  std::size_t nextBatchSize(std::size_t device) {
    std::lock_guard lock(mutex_);
    std::vector<double> working;
    for (std::size_t i = 0; i < devices_.size(); ++i) {
      if (sources_[i] && stats_.devices[i].failure.empty()) {
        working.push_back(seconds_per_frame_[i]);
      }
    }
    return batchSize(seconds_per_frame_[device], working, queue_.remaining());
  }

  // A device's thread: batches from the queue, two frames in flight (the device renders one
  // while the one before is read back and handed to the writers).
  void renderFrames(std::size_t index) {
    DeviceStats local;
    FrameSource& source = *sources_[index];
    std::vector<std::int64_t> batch;
    std::size_t handed = 0;                   // batch[..handed) are with the writers
    std::deque<Clock::time_point> submitted;  // when each frame in flight was submitted
    // Waits for the oldest frame in flight and hands it to the writers; false when stopped.
    auto handOff = [&] {
      const Clock::time_point waiting = Clock::now();
      FrameBuffer image = source.finish();
      const FrameTimings& timings = source.lastTimings();
      local.busy_seconds += secondsBetween(waiting, Clock::now());
      local.kernel_seconds += timings.kernel_seconds;
      local.read_seconds += timings.read_seconds;
      ++local.frames;
      {
        std::lock_guard lock(mutex_);
        seconds_per_frame_[index] = local.busy_seconds / static_cast<double>(local.frames);
      }
      const Clock::time_point started = submitted.front();
      submitted.pop_front();
      const Clock::time_point handing = Clock::now();
      const bool taken = writes_.push({batch[handed++], std::move(image), index, started});
      local.idle_seconds += secondsBetween(handing, Clock::now());
      return taken;
    };
    try {
      while (true) {
        const Clock::time_point waiting = Clock::now();
        batch = queue_.take(nextBatchSize(index));
        handed = 0;
        local.idle_seconds += secondsBetween(waiting, Clock::now());
        if (batch.empty()) break;
        std::size_t next = 0;
        for (; next < batch.size(); ++next) {
          if (options_.stop && options_.stop()) break;
          const Clock::time_point submitting = Clock::now();
          source.submit(batch[next], recycled(index));
          local.busy_seconds += secondsBetween(submitting, Clock::now());
          submitted.push_back(submitting);
          if (submitted.size() == 2 && !handOff()) return;
        }
        while (!submitted.empty()) {
          if (!handOff()) return;
        }
        if (next < batch.size()) {  // stopped
          queue_.giveBack(std::span(batch).subspan(next));
          queue_.stop();
          break;
        }
      }
    } catch (const Error& error) {
      // The frames in flight are lost with the device: they go back with the rest.
      queue_.giveBack(std::span(batch).subspan(handed));
      local.failure = error.what();
      std::lock_guard lock(mutex_);
      --working_;
      if (options_.warn) {
        options_.warn(fmt::format("device {} failed and left the job{}: {}", devices_[index].id,
                                  working_ > 0 ? "; its frames go to the others" : "",
                                  local.failure));
      }
    }
    std::lock_guard lock(mutex_);
    local.id = devices_[index].id;
    stats_.devices[index] = local;
  }

  void writeFrames() {
    double seconds = 0;
    while (std::optional<RenderedFrame> item = writes_.pop()) {
      try {
        const Clock::time_point start = Clock::now();
        if (options_.write) options_.write(item->frame, item->image);
        const Clock::time_point end = Clock::now();
        seconds += secondsBetween(start, end);
        queue_.finished();
        std::lock_guard lock(mutex_);
        if (options_.done) {
          options_.done(
              {item->frame, devices_[item->device].id, secondsBetween(item->started, end)});
        }
        // Its memory goes back to the device that rendered it, for a later frame.
        spare_[item->device].push_back(std::move(item->image));
      } catch (...) {
        std::lock_guard lock(mutex_);
        if (!error_) error_ = std::current_exception();
        queue_.stop();
        writes_.abort();
      }
    }
    std::lock_guard lock(mutex_);
    stats_.write_seconds += seconds;
  }

  std::span<const SequenceDevice> devices_;
  std::vector<std::unique_ptr<FrameSource>> sources_;  // null: the device could not open one
  const SequenceOptions& options_;
  FrameQueue queue_;
  WriteQueue writes_;
  std::mutex mutex_;  // stats_, seconds_per_frame_, spare_, error_, working_ and the callbacks
  std::size_t working_ = 0;  // devices still rendering
  SequenceStats stats_;
  std::vector<double> seconds_per_frame_;
  std::vector<std::vector<FrameBuffer>> spare_;  // per device: written frames' memory, to reuse
  std::exception_ptr error_;
};

}  // namespace

SequenceStats renderFrames(Span<const SequenceDevice> devices, Span<const std::int64_t> frames,
                           const SequenceOptions& options) {
  return Scheduler(devices, frames, options).run();
}

std::size_t batchSize(double seconds_per_frame, Span<const double> working, std::size_t remaining) {
  double total_speed = 0;
  for (const double seconds : working) {
    if (seconds <= 0) return 1;
    total_speed += 1.0 / seconds;
  }
  if (seconds_per_frame <= 0) return 1;
  const double share = (1.0 / seconds_per_frame) / total_speed;
  const double fair = share * static_cast<double>(remaining);
  return static_cast<std::size_t>(std::max(1.0, std::floor(fair / 4)));
}

std::size_t SequenceStats::frames() const {
  std::size_t rendered = 0;
  for (const DeviceStats& device : devices) rendered += device.frames;
  return rendered;
}

std::string statsJson(const SequenceStats& stats) {
  nlohmann::ordered_json json;
  json["wall_seconds"] = stats.wall_seconds;
  json["write_seconds"] = stats.write_seconds;
  for (const DeviceStats& device : stats.devices) {
    nlohmann::ordered_json entry = {{"id", device.id},
                                    {"frames", device.frames},
                                    {"busy_seconds", device.busy_seconds},
                                    {"kernel_seconds", device.kernel_seconds},
                                    {"read_seconds", device.read_seconds},
                                    {"idle_seconds", device.idle_seconds}};
    if (!device.failure.empty()) entry["failure"] = device.failure;
    json["devices"].push_back(entry);
  }
  json["out_of_range"] = {{"clamped", stats.out_of_range.clamped},
                          {"nan", stats.out_of_range.not_a_number}};
  return json.dump(2) + "\n";
}

int writerCount(const SequenceOptions& options) {
  if (options.writers > 0) return options.writers;
  // One file per thread, each encoded on one thread: on 2 cores, 48 frames of perlin written
  // as ZIP 1.66x faster than one writer and 1.14x faster than one writer using OpenEXR's
  // threads (docs/performance.md). At most 8: each holds frames in memory.
  return static_cast<int>(std::clamp(std::thread::hardware_concurrency(), 1u, 8u));
}

}  // namespace noisefarm
