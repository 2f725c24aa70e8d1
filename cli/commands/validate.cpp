// `noisefarm validate`: checks a job completely, without touching a device or a file.
#include <fmt/format.h>

#include "commands/job_options.h"
#include "noisefarm/renderer.h"

namespace noisefarm::cli {

Command addValidateCommand(CLI::App& parent, const GlobalOptions& global) {
  auto options = std::make_shared<JobOptions>();
  auto print = std::make_shared<bool>(false);
  CLI::App* app = parent.add_subcommand("validate", "Check a job file without rendering");
  options->addTo(*app);
  app->add_flag("--print", *print, "print the job with every key resolved, as TOML");
  auto print_source = std::make_shared<bool>(false);
  app->add_flag("--print-source", *print_source,
                "print the OpenCL C program the job's frames are rendered with");
  app->footer(
      "\nExamples:\n"
      "  noisefarm validate examples/perlin.toml\n"
      "  noisefarm validate --print              # the built-in default job, fully resolved\n"
      "  noisefarm validate --print-source --set pattern.type=perlin-improved   # its OpenCL C");
  return {app, [options, print, print_source, &global] {
            const Job job = options->load();
            if (*print_source) {
              fmt::print("{}", renderProgramSource(job));
            } else if (*print) {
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
