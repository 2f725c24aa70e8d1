// `noisefarm render`: renders a job's frames to EXR (and a PNG preview of the first frame).
#include <fmt/format.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>

#include "commands/job_options.h"
#include "noisefarm/device.h"
#include "noisefarm/error.h"
#include "noisefarm/output.h"
#include "noisefarm/renderer.h"

namespace noisefarm::cli {
namespace {

// Progress on a terminal is one redrawn bar; in a log, one plain line per frame.
class Progress {
 public:
  Progress(std::size_t total, bool quiet) : total_(total), quiet_(quiet), bar_(isatty(1) != 0) {
    if (!bar_) std::setvbuf(stdout, nullptr, _IOLBF, 0);
  }

  void frameDone(std::int64_t frame, const std::string& device, double seconds,
                 const std::filesystem::path& path) {
    ++done_;
    if (quiet_) return;
    if (!bar_) {
      std::printf("frame %lld device %s %.3f s %s\n", static_cast<long long>(frame), device.c_str(),
                  seconds, path.c_str());
      return;
    }
    total_seconds_ += seconds;
    constexpr int kWidth = 30;
    const int filled = static_cast<int>(kWidth * done_ / total_);
    const double fps = static_cast<double>(done_) / total_seconds_;
    const double eta = static_cast<double>(total_ - done_) / fps;
    std::printf("\r[%s%s] %zu/%zu frames  %.1f frames/s  ETA %.0f s ",
                std::string(filled, '#').c_str(), std::string(kWidth - filled, '.').c_str(), done_,
                total_, fps, eta);
    if (done_ == total_) std::printf("\n");
    std::fflush(stdout);
  }

 private:
  std::size_t total_;
  std::size_t done_ = 0;
  double total_seconds_ = 0;
  bool quiet_;
  bool bar_;
};

}  // namespace

Command addRenderCommand(CLI::App& parent, const GlobalOptions& global) {
  auto options = std::make_shared<JobOptions>();
  auto csv = std::make_shared<bool>(false);
  CLI::App* app = parent.add_subcommand("render", "Render a job's frames to OpenEXR");
  options->addTo(*app);
  app->add_flag("--csv", *csv,
                "Also write each frame's values as text beside it (.csv): \"x,value\" lines for "
                "a one-row frame (a 1D signal), else a row of values per line");
  app->footer(
      "\nWithout a job file, renders the built-in default job, 48 looping frames of fire, to\n"
      "./out/ (see `noisefarm validate --print`); with --set pattern.type=TYPE, 48 frames of\n"
      "TYPE drifting instead. Every key is validated before any device work or file is created.\n"
      "\nExamples:\n"
      "  noisefarm render\n"
      "  noisefarm render examples/perlin.toml --frames 1-10\n"
      "  noisefarm render job.toml --set output.width=1920 --set output.height=1080\n"
      "  noisefarm render --set pattern.type=colored --set pattern.dimensions=1 \\\n"
      "      --set output.height=1 --set output.width=4096 --frames 1 --csv\n"
      "  noisefarm --device 0:0 render job.toml --set output.compression=dwaa");
  return {
      app, [options, csv, &global] {
        const Job job = options->load();
        global.trace(fmt::format("job {} validated: {} frames, hash {}", job.source,
                                 job.output.frames.size(), job.hash));
        std::vector<Device> devices = openDevices(global.devices);
        global.trace(fmt::format("{} device(s) opened; rendering on {} ({})", devices.size(),
                                 devices.front().info().id, devices.front().info().name));

        // Prepared before any file exists: a frame the device cannot hold is refused first.
        FrameRenderer renderer(devices.front(), job, {.values = *csv});
        global.trace("program built");

        const auto& frames = job.output.frames.frames();
        const std::filesystem::path folder = job.output.framePath(frames.front()).parent_path();
        std::error_code error;
        if (!folder.empty() && !std::filesystem::create_directories(folder, error) && error) {
          throw IoError(folder.string(), error.message());
        }
        // Videos of sequences only, fed frame by frame.
        const bool sequence = frames.size() > 1;
        VideoPreview video(job.output, sequence && job.preview.mp4, sequence && job.preview.gif,
                           job.preview.tone);
        if (sequence && (job.preview.mp4 || job.preview.gif) && !video.active() && !global.quiet) {
          std::fprintf(stderr,
                       "noisefarm: ffmpeg not found, so no MP4/GIF preview (install ffmpeg, "
                       "or --preview png)\n");
        }
        Progress progress(frames.size(), global.quiet);
        for (std::size_t i = 0; i < frames.size(); ++i) {
          const auto start = std::chrono::steady_clock::now();
          const std::int64_t frame = frames[i];
          Image image = renderer.render(frame);
          if (i == 0) {
            global.trace(fmt::format(
                "first kernel launched at {:.1f} ms",
                std::chrono::duration<double, std::milli>(renderer.firstLaunch() - global.started)
                    .count()));
          }
          const std::filesystem::path path = job.output.framePath(frame);
          writeExr(path, image, job, frame);
          if (*csv) writeCsv(std::filesystem::path(path).replace_extension(".csv"), image);
          if (i == 0 && job.preview.png) {
            writePng(std::filesystem::path(path).replace_extension(".png"), image,
                     job.preview.tone);
          }
          video.addFrame(image);
          progress.frameDone(
              frame, renderer.device().info().id,
              std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(),
              path);
        }
        for (const std::filesystem::path& preview : video.finish()) {
          if (!global.quiet) std::printf("preview %s\n", preview.c_str());
        }
        global.trace("done");
        return 0;
      }};
}

}  // namespace noisefarm::cli
