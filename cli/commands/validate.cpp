// `noisefarm validate`: checks a job completely, without touching a device or a file.
#include <fmt/format.h>

#include "commands/job_options.h"

namespace noisefarm::cli {

Command addValidateCommand(CLI::App& parent, const GlobalOptions& global) {
  auto options = std::make_shared<JobOptions>();
  auto print = std::make_shared<bool>(false);
  CLI::App* app = parent.add_subcommand("validate", "Check a job file without rendering");
  options->addTo(*app);
  app->add_flag("--print", *print, "print the job with every key resolved, as TOML");
  app->footer(
      "\nExamples:\n"
      "  noisefarm validate examples/perlin.toml\n"
      "  noisefarm validate --print              # the built-in default job, fully resolved");
  return {app, [options, print, &global] {
            const Job job = options->load();
            if (*print) {
              fmt::print("{}", job.canonical);
            } else if (!global.quiet) {
              fmt::print("{}: valid: {} frames of {}x{} {}, job hash {}\n", job.source,
                         job.output.frames.size(), job.output.width, job.output.height,
                         job.pattern.root.type(), job.hash);
            }
            return 0;
          }};
}

}  // namespace noisefarm::cli
