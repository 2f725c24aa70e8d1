// SPDX-License-Identifier: Apache-2.0
// MP4 and GIF previews: frames piped to one ffmpeg process as raw 8-bit sRGB (the same tone
// curve as the PNG preview), encoded to temporary files renamed into place when the sequence is
// complete.
#include <fcntl.h>
#include <fmt/format.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <utility>

#include "core/atomic_file.h"
#include "noisefarm/error.h"
#include "noisefarm/output.h"

extern char** environ;

namespace noisefarm {
namespace {

std::string lastLine(const std::filesystem::path& log) {
  std::ifstream stream(log);
  std::string line, last;
  while (std::getline(stream, line)) {
    if (!line.empty()) last = line;
  }
  return last.empty() ? "no message" : last;
}

}  // namespace

VideoPreview::VideoPreview(int width, int height, double fps, const std::filesystem::path& mp4,
                           const std::filesystem::path& gif, PreviewTone tone)
    : tone_(std::move(tone)) {
  if (mp4.empty() && gif.empty()) return;
  const char* program = std::getenv("NOISEFARM_FFMPEG");
  const std::string ffmpeg = program != nullptr ? program : "ffmpeg";
  // Even sizes for H.264's 4:2:0; GIFs at most 480 pixels wide, their palette made from the
  // whole sequence.
  std::vector<std::string> args = {ffmpeg,     "-v",
                                   "error",    "-y",
                                   "-f",       "rawvideo",
                                   "-pix_fmt", "rgb24",
                                   "-s",       fmt::format("{}x{}", width, height),
                                   "-r",       fmt::format("{}", fps),
                                   "-i",       "-"};
  std::string graph = "[0:v]split=2[video][gif];";
  // Each file's temporary made here, exclusively and under a name no one can guess, then opened
  // by ffmpeg: it never writes through a link someone left at a name.
  if (!mp4.empty()) {
    outputs_.push_back(std::make_unique<detail::AtomicFile>(mp4));
    // Y'CbCr by BT.709's matrix in video range, as its tags say: ffmpeg converts by BT.601's
    // unless told, and players shift the colours of what is not tagged.
    graph +=
        "[video]pad=ceil(iw/2)*2:ceil(ih/2)*2,scale=out_color_matrix=bt709:out_range=tv,"
        "format=yuv420p[mp4];";
  } else {
    graph += "[video]nullsink;";
  }
  if (!gif.empty()) {
    outputs_.push_back(std::make_unique<detail::AtomicFile>(gif));
    graph +=
        "[gif]scale='min(480,iw)':-1:flags=lanczos,split[a][b];[a]palettegen=stats_mode=full[p];"
        "[b][p]paletteuse=dither=sierra2_4a[out_gif]";
  } else {
    graph += "[gif]nullsink";
  }
  args.insert(args.end(), {"-filter_complex", graph});
  for (const auto& file : outputs_) {
    if (file->finalPath().extension() == ".mp4") {
      args.insert(
          args.end(),
          {"-map",       "[mp4]", "-c:v",         "libx264", "-pix_fmt",         "yuv420p",
           "-crf",       "18",    "-colorspace",  "bt709",   "-color_primaries", "bt709",
           "-color_trc", "bt709", "-color_range", "tv",      "-movflags",        "+faststart",
           "-f",         "mp4"});
    } else {
      args.insert(args.end(), {"-map", "[out_gif]", "-loop", "0", "-f", "gif"});
    }
    args.push_back(file->temporaryPath().string());
  }
  // ffmpeg's messages, in a file of its own (not one at a name someone could have linked).
  std::string log = (std::filesystem::temp_directory_path() / "noisefarm-ffmpeg-XXXXXX").string();
  const int log_fd = ::mkostemp(log.data(), O_CLOEXEC);
  if (log_fd < 0) {
    throw IoError(log, fmt::format("cannot create ffmpeg's log: {}", std::strerror(errno)));
  }
  log_ = log;
  int pipe_fds[2];
  if (::pipe2(pipe_fds, O_CLOEXEC) != 0) {
    ::close(log_fd);
    throw IoError(outputs_.front()->finalPath().string(), std::strerror(errno));
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, pipe_fds[0], 0);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_adddup2(&actions, log_fd, 2);
  std::vector<char*> argv;
  argv.reserve(args.size() + 1);
  for (std::string& arg : args) argv.push_back(arg.data());
  argv.push_back(nullptr);
  const int status = posix_spawnp(&pid_, ffmpeg.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(pipe_fds[0]);
  ::close(log_fd);
  if (status != 0) {  // not installed: no video previews
    close(pipe_fds[1]);
    pid_ = -1;
    outputs_.clear();
    std::error_code error;
    std::filesystem::remove(log_, error);
    return;
  }
  stdin_ = pipe_fds[1];
}

VideoPreview::~VideoPreview() {
  if (pid_ <= 0) return;
  if (stdin_ >= 0) close(stdin_);
  kill(pid_, SIGTERM);
  int status = 0;
  waitpid(pid_, &status, 0);
  std::error_code error;
  std::filesystem::remove(log_, error);
}  // the temporaries go with outputs_

void VideoPreview::addFrame(const FrameBuffer& image) {
  if (stdin_ < 0) return;
  const std::vector<std::uint8_t> rgb = previewRgb(image, tone_);
  const std::uint8_t* data = rgb.data();
  std::size_t left = rgb.size();
  while (left > 0) {
    const ssize_t written = write(stdin_, data, left);
    if (written < 0 && errno == EINTR) continue;
    if (written <= 0) {  // ffmpeg has gone: finish() reports why
      close(stdin_);
      stdin_ = -1;
      return;
    }
    data += written;
    left -= static_cast<std::size_t>(written);
  }
}

std::vector<std::filesystem::path> VideoPreview::finish() {
  if (pid_ <= 0) return {};
  if (stdin_ >= 0) close(stdin_);
  stdin_ = -1;
  int status = 0;
  while (waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
  }
  pid_ = -1;
  const std::string reason = WIFEXITED(status) && WEXITSTATUS(status) == 0 ? "" : lastLine(log_);
  std::error_code error;
  std::filesystem::remove(log_, error);
  if (!reason.empty()) {
    throw IoError(outputs_.front()->finalPath().string(), "ffmpeg failed: " + reason);
  }
  std::vector<std::filesystem::path> written;
  for (const auto& file : outputs_) {
    file->commit();
    written.push_back(file->finalPath());
  }
  return written;
}

}  // namespace noisefarm
