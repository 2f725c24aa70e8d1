// SPDX-License-Identifier: Apache-2.0
// `noisefarm preview`, a farm's final task: the sequence's previews from its EXR files.
#include "commands/previews.h"

#include <fmt/format.h>

#include <cstdio>

#include "commands/job_options.h"
#include "noisefarm/error.h"
#include "noisefarm/output.h"

namespace noisefarm::cli {

SessionOptions sessionReporting(const GlobalOptions& global, SessionOptions plan) {
  plan.warn = GlobalOptions::warn;
  plan.previewed = [&global](const std::filesystem::path& path) {
    if (!global.quiet) std::printf("preview %s\n", path.c_str());
  };
  return plan;
}

Command addPreviewCommand(CLI::App& parent, const GlobalOptions& global) {
  auto options = std::make_shared<JobOptions>();
  CLI::App* app = parent.add_subcommand(
      "preview", "Write a rendered sequence's previews (PNG, MP4, GIF) from its EXR frames");
  options->addTo(*app);
  app->footer(
      "\nEvery frame of the job must be written whole by this job (as `render --resume` checks);\n"
      "otherwise nothing is written and the exit code is 3. This is a farm's final task, run\n"
      "after every chunk (`noisefarm farm slurm` submits it so).\n"
      "\nExamples:\n"
      "  noisefarm preview job.toml\n"
      "  noisefarm preview job.toml --frames 1001-1240 --preview mp4");
  return {app, [options, &global] {
            const Job job = options->load();
            std::size_t incomplete = 0;
            std::string first;
            for (std::int64_t frame : job.output.frames.frames()) {
              const std::filesystem::path path = job.output.framePath(frame);
              const FrameCheck check = checkFrame(path, job, frame);
              if (check.state == FrameState::kComplete) continue;
              if (incomplete++ == 0) first = fmt::format("{} is {}", path.string(), check.reason);
            }
            if (incomplete > 0) {
              throw Error(fmt::format("{} of {} frames are not written whole ({}): render them "
                                      "first (noisefarm render --resume)",
                                      incomplete, job.output.frames.size(), first),
                          ExitCode::kOutputFailure);
            }
            if (job.preview.png) {
              const std::filesystem::path path =
                  job.output.framePath(job.output.frames.frames().front());
              const std::filesystem::path png =
                  std::filesystem::path(path).replace_extension(".png");
              writePng(png, readExr(path, job.output.pixels()), job.preview.tone);
              if (!global.quiet) std::printf("preview %s\n", png.c_str());
            }
            writeVideoPreviews(job, sessionReporting(global), [] { return false; });
            return 0;
          }};
}

}  // namespace noisefarm::cli
