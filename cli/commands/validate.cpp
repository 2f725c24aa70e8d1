// SPDX-License-Identifier: Apache-2.0
// `noisefarm validate`: checks a job completely, without touching a device or a file.
#include <fmt/format.h>

#include <sstream>
#include <string>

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
      "  noisefarm -v validate examples/fbm.toml  # also the tree as compiled: auto octaves\n"
      "  noisefarm validate --print              # the built-in default job, fully resolved\n"
      "  noisefarm validate --print-source --set pattern.type=perlin-improved   # its OpenCL C");
  return {app, [options, print, print_source, &global] {
            const Job job = options->load();
            if (*print_source) {
              fmt::print("{}", renderProgramSource(job));
            } else if (*print) {
              fmt::print("{}", job.canonical);
            } else if (!global.quiet) {
              const std::size_t frames = job.output.frames.size();
              fmt::print("{}: valid: {} frame{} of {}x{} {}, job hash {}\n", job.source, frames,
                         frames == 1 ? "" : "s", job.output.width, job.output.height,
                         job.pattern.root.type(), job.hash);
            }
            if (global.verbose && !*print_source) {
              // The tree as it is compiled, one line a node (the program's own comments on
              // them): what "auto" octaves came to at this frame's size, what a flow loops.
              std::istringstream source(renderProgramSource(job));
              for (std::string line; std::getline(source, line);) {
                if (line.starts_with("// pattern")) global.trace(line.substr(3));
              }
            }
            return 0;
          }};
}

}  // namespace noisefarm::cli
