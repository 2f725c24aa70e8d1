// `noisefarm render`: renders a job's frames to EXR on every chosen device, with its previews.
#include <fmt/format.h>
#include <unistd.h>

#include <atomic>
#include <cctype>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>

#include "commands/job_options.h"
#include "commands/previews.h"
#include "noisefarm/device.h"
#include "noisefarm/error.h"
#include "noisefarm/output.h"
#include "noisefarm/renderer.h"
#include "noisefarm/sequence.h"

namespace noisefarm::cli {
namespace {

// Progress on a terminal is one redrawn bar (with each device's share: frames finish on several
// devices at once, so the rate is frames over wall time). In a log, lines farm software parses:
// per frame `Saved: '<path>'` and `Progress: NN%` (as Blender's are matched), with
// `ALF_PROGRESS NN%` for Tractor when asked.
class Progress {
 public:
  Progress(std::size_t total, bool quiet, bool alf)
      : total_(total), quiet_(quiet), alf_(alf), bar_(isatty(1) != 0 && !alf) {
    if (!bar_) std::setvbuf(stdout, nullptr, _IOLBF, 0);
  }

  void frameDone(std::int64_t frame, const std::string& device, double seconds,
                 const std::filesystem::path& path) {
    ++done_;
    if (quiet_) return;
    const int percent = static_cast<int>(100 * done_ / total_);
    if (!bar_) {
      std::printf("Saved: '%s' (frame %lld, device %s, %.3f s)\nProgress: %d%% (%zu/%zu frames)\n",
                  path.c_str(), static_cast<long long>(frame), device.c_str(), seconds, percent,
                  done_, total_);
      if (alf_) std::printf("ALF_PROGRESS %d%%\n", percent);
      return;
    }
    ++per_device_[device];
    constexpr int kWidth = 30;
    const int filled = static_cast<int>(kWidth * done_ / total_);
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
    const double fps = static_cast<double>(done_) / elapsed;
    const double eta = static_cast<double>(total_ - done_) / fps;
    std::string shares;
    for (const auto& [id, count] : per_device_) {
      shares += fmt::format("  {} {:.0f}%", id,
                            100.0 * static_cast<double>(count) / static_cast<double>(done_));
    }
    std::printf("\r[%s%s] %zu/%zu frames  %.1f frames/s  ETA %.0f s %s ",
                std::string(filled, '#').c_str(), std::string(kWidth - filled, '.').c_str(), done_,
                total_, fps, eta, shares.c_str());
    if (done_ == total_) std::printf("\n");
    std::fflush(stdout);
  }

 private:
  std::size_t total_;
  std::size_t done_ = 0;
  std::chrono::steady_clock::time_point started_ = std::chrono::steady_clock::now();
  std::map<std::string, std::size_t> per_device_;  // frames each device rendered
  bool quiet_;
  bool alf_;
  bool bar_;
};

// The host memory a job may use: what the kernel says is available, or less where a cgroup
// (a container, a farm's task) allows less.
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
  return available;
}

// Refuses, before any frame, a job whose frames in flight on `devices` devices need more host
// memory than `limit_mib` (0: what is available). Throws JobError naming the limit.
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

// The first SIGINT or SIGTERM stops a render cleanly (the frames rendered are written, no
// file is left half-written); one that comes a second or more later ends the process at once.
// Repeats within that second are the same request: `timeout`, and farm schedulers, signal the
// process and then its whole process group, so one stop often arrives twice.
std::atomic<int> g_stop_signal{0};
std::atomic<std::int64_t> g_first_stop_ns{0};
constexpr std::int64_t kRepeatedStopNs = 1'000'000'000;

void onStopSignal(int signal_number) {
  timespec now{};
  clock_gettime(CLOCK_MONOTONIC, &now);  // async-signal-safe, unlike std::chrono's clocks
  const std::int64_t now_ns = std::int64_t{now.tv_sec} * 1'000'000'000 + now.tv_nsec;
  std::int64_t unset = 0;
  if (g_first_stop_ns.compare_exchange_strong(unset, now_ns)) {
    g_stop_signal = signal_number;
  } else if (now_ns - unset >= kRepeatedStopNs) {
    std::signal(signal_number, SIG_DFL);
    std::raise(signal_number);
  }
}

}  // namespace

Command addRenderCommand(CLI::App& parent, const GlobalOptions& global) {
  auto options = std::make_shared<JobOptions>();
  auto csv = std::make_shared<bool>(false);
  auto output = std::make_shared<std::string>("files");
  auto stats_path = std::make_shared<std::string>();
  auto max_tile = std::make_shared<std::size_t>(0);
  auto chunk_text = std::make_shared<std::string>();
  auto resume = std::make_shared<bool>(false);
  auto alf_progress = std::make_shared<bool>(false);
  auto max_memory_mib = std::make_shared<std::uint64_t>(0);
  auto writers = std::make_shared<int>(0);
  CLI::App* app = parent.add_subcommand("render", "Render a job's frames to OpenEXR");
  options->addTo(*app);
  app->add_flag("--csv", *csv,
                "Also write each frame's values as text beside it (.csv): \"x,value\" lines for "
                "a one-row frame (a 1D signal), else a row of values per line");
  app->add_option("--output", *output,
                  "files: write frames and previews; none: render and read back only (for "
                  "measuring)")
      ->check(CLI::IsMember({"files", "none"}));
  app->add_option("--stats", *stats_path,
                  "write a JSON summary: per device frames, busy, kernel, read-back and idle "
                  "seconds; the writers' seconds; wall time")
      ->type_name("FILE");
  app->add_option("--max-tile", *max_tile,
                  "render frames in bands of at most this many pixels (the result is identical; "
                  "frames larger than a device allocates are banded anyway)")
      ->type_name("PIXELS")
      ->check(CLI::PositiveNumber);
  app->add_option("--chunk", *chunk_text,
                  "render only the I-th of N contiguous, near-equal chunks of the frames (a farm "
                  "task's share; the last chunk ends on the last frame)")
      ->type_name("I/N");
  app->add_flag("--resume", *resume,
                "skip frames already written whole by this job (read back and checked against "
                "the job's hash); render missing, truncated, foreign or stale ones");
  app->add_option("--max-memory", *max_memory_mib,
                  "host memory the frames in flight may take (default: what is available); a "
                  "job that needs more is refused before rendering")
      ->type_name("MIB")
      ->check(CLI::PositiveNumber);
  app->add_option("--writers", *writers,
                  "threads encoding and writing frames, each its own file (default: one per "
                  "hardware thread, at most 8)")
      ->type_name("N")
      ->check(CLI::Range(1, 256).description(""));
  app->add_flag("--alf-progress", *alf_progress,
                "also print ALF_PROGRESS NN% lines, for Tractor (and never a progress bar)");
  app->footer(
      "\nWithout a job file, renders the built-in default job, 48 looping frames of fire, to\n"
      "./out/ (see `noisefarm validate --print`); with --set pattern.type=TYPE, 48 frames of\n"
      "TYPE drifting instead. Every key is validated before any device work or file is created.\n"
      "Frames are shared among all the devices chosen (--device, --devices), in batches sized\n"
      "to each one's speed, while writer threads encode earlier frames.\n"
      "\nExamples:\n"
      "  noisefarm render\n"
      "  noisefarm render examples/perlin.toml --frames 1-10\n"
      "  noisefarm render job.toml --set output.width=1920 --set output.height=1080\n"
      "  noisefarm render --set pattern.type=colored --set pattern.dimensions=1 \\\n"
      "      --set output.height=1 --set output.width=4096 --frames 1 --csv\n"
      "  noisefarm --device 0:0 render job.toml --set output.compression=dwaa\n"
      "  noisefarm render job.toml --fast              # larger files, encoded faster\n"
      "  noisefarm render job.toml --output none --stats stats.json   # throughput only\n"
      "  noisefarm render job.toml --frames 1001-1240 --chunk 3/8 --resume   # a farm task\n"
      "\nLogs (stdout not a terminal): per frame \"Saved: '<path>'\" and \"Progress: NN%\" lines;\n"
      "errors start with ERROR: on stderr. Exit codes: 0 every requested frame written, 1 render\n"
      "failure (retry), 2 bad job or arguments (do not retry), 3 output I/O failure (disk full,\n"
      "permissions), 130/143 interrupted by SIGINT/SIGTERM. See docs/farm.md.");
  return {
      app, [options, csv, output, stats_path, max_tile, chunk_text, resume, alf_progress,
            max_memory_mib, writers, &global] {
        const Job job = options->load();
        FrameSet frames = job.output.frames;
        if (!chunk_text->empty()) {
          try {
            const ChunkSpec chunk = ChunkSpec::parse(*chunk_text);
            frames = frames.chunk(chunk.index, chunk.count);
          } catch (const std::invalid_argument& error) {
            throw JobError("", "--chunk", error.what());
          }
        }
        global.trace(fmt::format("job {} validated: {} frames ({}), hash {}", job.source,
                                 frames.size(), frames.spec(), job.hash));
        const bool files = *output == "files";
        if (*resume && !files) throw JobError("", "--resume", "needs --output files");
        if (frames.empty()) {
          if (!global.quiet) {
            std::printf("chunk %s of %zu frames holds none: nothing to render\n",
                        chunk_text->c_str(), job.output.frames.size());
          }
          return 0;
        }
        std::vector<std::int64_t> todo = frames.frames();
        if (files) {
          // What a killed run left of these frames; other chunks' frames are theirs.
          std::vector<std::filesystem::path> finals;
          for (std::int64_t frame : todo) {
            const std::filesystem::path path = job.output.framePath(frame);
            finals.push_back(path);
            if (*csv) finals.push_back(std::filesystem::path(path).replace_extension(".csv"));
            if (job.preview.png) {
              finals.push_back(std::filesystem::path(path).replace_extension(".png"));
            }
          }
          const std::size_t stale = removeStaleTemporaries(finals);
          global.trace(fmt::format("{} temporary file(s) of a killed run removed", stale));
        }
        if (*resume) {
          std::erase_if(todo, [&](std::int64_t frame) {
            const std::filesystem::path path = job.output.framePath(frame);
            const FrameCheck check = checkFrame(path, job, frame);
            if (check.state == FrameState::kDamaged || check.state == FrameState::kForeign) {
              std::fprintf(stderr, "WARNING: %s is %s: rendering it again\n", path.c_str(),
                           check.reason.c_str());
            }
            return check.state == FrameState::kComplete;
          });
          if (!global.quiet) {
            std::printf("resume: %zu of %zu frames already written, %zu to render\n",
                        frames.size() - todo.size(), frames.size(), todo.size());
          }
        }
        SequenceOptions sequence;
        sequence.render.values = *csv;
        sequence.render.max_tile_pixels = *max_tile;
        sequence.writers = *writers;
        std::vector<Device> devices;
        if (!todo.empty()) {
          devices = global.openChosenDevices();
          global.trace(fmt::format("{} device(s) opened", devices.size()));
          checkHostMemory(job, sequence, devices.size(), *max_memory_mib);
        }
        std::once_flag folder_made;
        Progress progress(todo.size(), global.quiet, *alf_progress);
        if (files) {
          // The folder appears with the first frame: a job no device can render makes none.
          sequence.write = [&](std::int64_t frame, const Image& image) {
            std::call_once(folder_made, [&] {
              const std::filesystem::path folder = job.output.framePath(frame).parent_path();
              std::error_code error;
              if (!folder.empty() && !std::filesystem::create_directories(folder, error) && error) {
                throw IoError(folder.string(), error.message());
              }
            });
            const std::filesystem::path path = job.output.framePath(frame);
            writeExr(path, image, job, frame);
            if (*csv) writeCsv(std::filesystem::path(path).replace_extension(".csv"), image);
            if (frame == job.output.frames.frames().front() && job.preview.png) {
              writePng(std::filesystem::path(path).replace_extension(".png"), image,
                       job.preview.tone);
            }
          };
        }
        sequence.done = [&](const FrameDone& done) {
          progress.frameDone(done.frame, done.device, done.seconds,
                             files ? job.output.framePath(done.frame) : "-");
        };
        sequence.warn = [&](const std::string& message) {
          std::fprintf(stderr, "WARNING: %s\n", message.c_str());
        };
        sequence.stop = [] { return g_stop_signal != 0; };
        std::signal(SIGINT, onStopSignal);
        std::signal(SIGTERM, onStopSignal);
        const SequenceStats stats =
            todo.empty() ? SequenceStats{} : renderSequence(devices, job, todo, sequence);
        if (stats.stopped || g_stop_signal != 0) {
          std::size_t rendered = 0;
          for (const DeviceStats& device : stats.devices) rendered += device.frames;
          std::fprintf(stderr, "ERROR: stopped by %s: %zu of %zu frames rendered\n",
                       g_stop_signal == SIGINT ? "SIGINT" : "SIGTERM", rendered, todo.size());
          return 128 + g_stop_signal.load();
        }
        if (!todo.empty()) {
          global.trace(fmt::format(
              "first kernel launched at {:.1f} ms",
              std::chrono::duration<double, std::milli>(stats.first_launch - global.started)
                  .count()));
        }
        global.trace(fmt::format("{} frames in {:.2f} s", todo.size(), stats.wall_seconds));
        if (!stats_path->empty()) {
          std::ofstream(*stats_path) << statsJson(stats);
        }
        // Previews of the whole sequence: a chunk has only part of it (a farm's final task
        // makes them, with `noisefarm preview`).
        if (files && chunk_text->empty()) {
          writeVideos(job, global.quiet, [] { return g_stop_signal != 0; });
        }
        if (g_stop_signal != 0) return 128 + g_stop_signal.load();
        global.trace("done");
        return 0;
      }};
}

}  // namespace noisefarm::cli
