// SPDX-License-Identifier: Apache-2.0
// A render of a job's frames to its files: planning, writing each frame, previews; and the
// host-memory check every render makes first.
#include "noisefarm/render_session.h"

#include <fmt/format.h>
#include <sys/resource.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <fstream>
#include <string_view>
#include <utility>

#include "core/frame_lock.h"
#include "noisefarm/error.h"
#include "noisefarm/output.h"

namespace noisefarm {
namespace {

std::filesystem::path besideFrame(const std::filesystem::path& frame, const char* extension) {
  return std::filesystem::path(frame).replace_extension(extension);
}

// A field of /proc/self/status in bytes ("VmSize:  123 kB"), 0 where unknown.
std::uint64_t ownStatusBytes(std::string_view field) {
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);) {
    if (line.starts_with(field) && line.size() > field.size() && line[field.size()] == ':') {
      return std::strtoull(line.c_str() + field.size() + 1, nullptr, 10) * 1024;
    }
  }
  return 0;
}

// The host memory a job may use: what the kernel says is available, or less where a cgroup
// (a container, a farm's task) allows less, or where this process's own limits (ulimit -v,
// ulimit -d) leave less room than it already takes. A limit passed would make the driver abort.
std::uint64_t availableHostBytes() {
  std::uint64_t available = 0;
  std::ifstream meminfo("/proc/meminfo");
  for (std::string line; std::getline(meminfo, line);) {
    if (line.starts_with("MemAvailable:")) available = std::stoull(line.substr(13)) * 1024;
  }
  std::ifstream cgroup("/sys/fs/cgroup/memory.max");
  std::string limit;
  if (cgroup >> limit && !limit.empty() && std::isdigit(static_cast<unsigned char>(limit[0]))) {
    available = std::min<std::uint64_t>(available, std::stoull(limit));
  }
  for (const auto& [resource, field] :
       {std::pair{RLIMIT_AS, "VmSize"}, std::pair{RLIMIT_DATA, "VmData"}}) {
    struct rlimit own {};
    if (::getrlimit(resource, &own) != 0 || own.rlim_cur == RLIM_INFINITY) continue;
    const std::uint64_t used = ownStatusBytes(field);
    available = std::min<std::uint64_t>(available, own.rlim_cur > used ? own.rlim_cur - used : 1);
  }
  return available;
}

}  // namespace

RenderSession::RenderSession(const Job& job, Span<const std::int64_t> frames,
                             SessionOptions options)
    : job_(job), options_(std::move(options)), frames_(frames.begin(), frames.end()) {
  if (!options_.files) return;
  // What a killed run left of these frames; other chunks' frames are theirs.
  std::vector<std::filesystem::path> finals;
  for (const std::int64_t frame : frames_) {
    const std::filesystem::path path = job_.output.framePath(frame);
    finals.push_back(path);
    if (options_.csv) finals.push_back(besideFrame(path, ".csv"));
    if (job_.preview.png) finals.push_back(besideFrame(path, ".png"));
  }
  stale_removed_ = removeStaleTemporaries(finals);
  if (!options_.resume) return;
  std::erase_if(frames_, [&](std::int64_t frame) {
    const std::filesystem::path path = job_.output.framePath(frame);
    const FrameCheck check = checkFrame(path, job_, frame);
    if ((check.state == FrameState::kDamaged || check.state == FrameState::kForeign) &&
        options_.warn) {
      options_.warn(fmt::format("{} is {}: rendering it again", path.string(), check.reason));
    }
    return check.state == FrameState::kComplete;
  });
  skipped_ = frames.size() - frames_.size();
}

RenderSession::~RenderSession() = default;

void RenderSession::claimFrames() {
  if (!options_.files || frames_.empty()) return;
  const std::filesystem::path folder = job_.output.framePath(frames_.front()).parent_path();
  std::error_code error;
  if (!folder.empty() && !std::filesystem::create_directories(folder, error) && error) {
    throw IoError(folder.string(), error.message());
  }
  lock_ = std::make_unique<detail::FrameLock>(job_.output.lockPath(), frames_);
  if (lock_->unsupported() && options_.warn) {
    options_.warn(
        fmt::format("the file system of '{}' has no locks: nothing keeps another run "
                    "of these frames from rendering them at the same time",
                    printable(folder.string())));
  }
}

SequenceOptions RenderSession::sequenceOptions() const {
  SequenceOptions sequence;
  sequence.render.values = options_.csv;
  if (options_.files) {
    sequence.write = [this](std::int64_t frame, const FrameBuffer& image) { write(frame, image); };
  }
  return sequence;
}

void RenderSession::write(std::int64_t frame, const FrameBuffer& image) const {
  const std::filesystem::path path = job_.output.framePath(frame);
  const OutOfRange held = writeExr(path, image, job_, frame);
  if (held.any()) {
    clamped_ += held.clamped;
    not_a_number_ += held.not_a_number;
    if (options_.warn) {
      const bool half = job_.output.pixel == PixelType::kHalf;
      options_.warn(fmt::format(
          "frame {}: {} value(s) beyond what {} holds stored as {}, {} NaN stored as 0{}", frame,
          held.clamped, half ? "half" : "float", half ? "+-65504" : "+-3.4e38", held.not_a_number,
          half && held.clamped > 0 ? " (output.pixel = \"float\" holds them)" : ""));
    }
  }
  if (options_.csv) writeCsv(besideFrame(path, ".csv"), image);
  if (frame == job_.output.frames.frames().front() && job_.preview.png) {
    PreviewTone tone = job_.preview.tone;
    tone.colorspace.clear();  // the frame as rendered, not as written
    writePng(besideFrame(path, ".png"), image, tone);
  }
}

void RenderSession::finish(const std::function<bool()>& stopped) const {
  if (options_.files && !options_.partial) writeVideoPreviews(job_, options_, stopped);
}

void writeVideoPreviews(const Job& job, const SessionOptions& options,
                        const std::function<bool()>& stopped) {
  const auto& frames = job.output.frames.frames();
  if (frames.size() < 2 || (!job.preview.mp4 && !job.preview.gif)) return;
  const OutputSettings& output = job.output;
  VideoPreview video(output.width, output.height, output.fps,
                     job.preview.mp4 ? output.sequencePath(".mp4") : std::filesystem::path(),
                     job.preview.gif ? output.sequencePath(".gif") : std::filesystem::path(),
                     job.preview.tone);
  if (!video.active()) {
    if (options.warn) {
      options.warn("ffmpeg not found, so no MP4/GIF preview (install ffmpeg, or --preview png)");
    }
    return;
  }
  for (const std::int64_t frame : frames) {
    if (stopped()) return;  // the preview's temporary files go with `video`
    video.addFrame(readExr(job.output.framePath(frame), job.output.pixels()));
  }
  for (const std::filesystem::path& preview : video.finish()) {
    if (options.previewed) options.previewed(preview);
  }
}

void checkHostMemory(const Job& job, const SequenceOptions& sequence, std::size_t devices,
                     std::uint64_t limit_mib) {
  const std::uint64_t needed = sequenceHostBytes(job, sequence, devices);
  const std::uint64_t limit = limit_mib > 0 ? limit_mib << 20 : availableHostBytes();
  if (limit == 0 || needed <= limit) return;
  throw JobError("", limit_mib > 0 ? "--max-memory" : "output.width",
                 fmt::format("{}x{} frames on {} device(s) need about {} MiB of host memory in "
                             "flight, more than the {} MiB {}: render smaller frames, on fewer "
                             "devices (--device), or raise the limit with --max-memory MIB",
                             job.output.width, job.output.height, devices, needed >> 20,
                             limit >> 20, limit_mib > 0 ? "--max-memory allows" : "available"));
}

}  // namespace noisefarm
