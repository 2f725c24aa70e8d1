// SPDX-License-Identifier: Apache-2.0
// `noisefarm render`: renders a job's frames to EXR on every chosen device, with its previews.
#include <fmt/format.h>

#include <cstdio>
#include <filesystem>

#include "commands/job_options.h"
#include "commands/previews.h"
#include "commands/progress.h"
#include "commands/render_flags.h"
#include "commands/stop_signal.h"
#include "noisefarm/device.h"
#include "noisefarm/error.h"
#include "noisefarm/output.h"
#include "noisefarm/sequence.h"

namespace noisefarm::cli {
namespace {

int render(const JobOptions& options, const RenderFlags& flags, const GlobalOptions& global) {
  const Job job = options.load();
  const FrameSet frames =
      flags.chunk_text.empty() ? job.output.frames : chunkOf(job.output.frames, flags.chunk_text);
  global.trace(fmt::format("job {} validated: {} frames ({}), hash {}", job.source, frames.size(),
                           frames.spec(), job.hash));
  const bool files = flags.output == "files";
  if (flags.resume && !files) throw JobError("", "--resume", "needs --output files");
  if (!flags.stats_path.empty()) {
    try {
      checkReplaceable(flags.stats_path);
    } catch (const IoError& refused) {
      throw JobError("", "--stats", refused.what());
    }
  }
  if (frames.empty()) {
    if (!global.quiet) {
      std::printf("chunk %s of %zu frames holds none: nothing to render\n",
                  flags.chunk_text.c_str(), job.output.frames.size());
    }
    return 0;
  }
  RenderSession session(job, frames.frames(),
                        sessionReporting(global, {.files = files,
                                                  .csv = flags.csv,
                                                  .resume = flags.resume,
                                                  .partial = !flags.chunk_text.empty()}));
  global.trace(fmt::format("{} temporary file(s) of a killed run removed", session.staleRemoved()));
  const std::vector<std::int64_t>& todo = session.frames();
  if (flags.resume && !global.quiet) {
    std::printf("resume: %zu of %zu frames already written, %zu to render\n", session.skipped(),
                frames.size(), todo.size());
  }
  SequenceOptions sequence = session.sequenceOptions();
  sequence.render.max_tile_pixels = flags.max_tile;
  sequence.writers = flags.writers;
  const std::vector<Device> devices =
      todo.empty() ? std::vector<Device>{} : global.openChosenDevices();
  global.trace(fmt::format("{} device(s) opened", devices.size()));
  checkHostMemory(job, sequence, devices.size(), flags.max_memory_mib);
  session.claimFrames();
  Progress progress(todo.size(), global.quiet, flags.alf_progress);
  sequence.done = [&](const FrameDone& done) {
    progress.frameDone(done.frame, done.device, done.seconds,
                       files ? job.output.framePath(done.frame) : "-");
  };
  sequence.warn = GlobalOptions::warn;
  sequence.stop = [] { return stopSignal() != 0; };
  catchStopSignals();
  SequenceStats stats =
      todo.empty() ? SequenceStats{} : renderSequence(devices, job, todo, sequence);
  stats.out_of_range = session.outOfRange();
  if (stats.stopped || stopSignal() != 0) return reportStop(stats.frames(), todo.size());
  if (!todo.empty()) {
    global.trace(fmt::format(
        "{} frames in {:.2f} s; first kernel launched at {:.1f} ms", todo.size(),
        stats.wall_seconds,
        std::chrono::duration<double, std::milli>(stats.first_launch - global.started).count()));
  }
  if (!flags.stats_path.empty()) writeTextFile(flags.stats_path, statsJson(stats));
  session.finish([] { return stopSignal() != 0; });
  if (stopSignal() != 0) return 128 + stopSignal();
  global.trace("done");
  return 0;
}

}  // namespace

Command addRenderCommand(CLI::App& parent, const GlobalOptions& global) {
  auto options = std::make_shared<JobOptions>();
  auto flags = std::make_shared<RenderFlags>();
  CLI::App* app = parent.add_subcommand("render", "Render a job's frames to OpenEXR");
  options->addTo(*app);
  flags->addTo(*app);
  app->footer(
      "\nWithout a job file, renders the built-in default job, 48 looping frames of fire, to\n"
      "./out/ (see `noisefarm validate --print`); with --set pattern.type=TYPE, the job of a\n"
      "file naming only that type instead: every key at the schema's default (`noisefarm\n"
      "schema`), one frame to out/noise.0001.exr. Every key is validated before any device work\n"
      "or file is created.\n"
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
      "errors start with ERROR: on stderr. Exit codes (docs/farm.md):\n" +
      exitCodesText());
  return {app, [options, flags, &global] { return render(*options, *flags, global); }};
}

}  // namespace noisefarm::cli
