// SPDX-License-Identifier: Apache-2.0
// `noisefarm warm`: fills the driver's and noisefarm's caches with what jobs' frames compile, so
// that every later process rendering them on this machine starts at once (a farm node pays
// the compile once, not once a task).
#include <fmt/format.h>

#include "commands/job_options.h"
#include "noisefarm/error.h"
#include "noisefarm/renderer.h"

namespace noisefarm::cli {

Command addWarmCommand(CLI::App& parent, const GlobalOptions& global) {
  auto files = std::make_shared<std::vector<std::string>>();
  auto options = std::make_shared<JobOptions>();
  CLI::App* app = parent.add_subcommand(
      "warm", "Compile jobs' programs into the caches, so that later renders start at once");
  app->add_option("jobs", *files, "job files (TOML); default: the built-in default job")
      ->type_name("JOB.toml ...");
  addSetOption(*app, options->overrides, "override a key of every job, repeatable");
  app->add_option("--max-pixels", options->limits.max_pixels,
                  "the most pixels a frame or input image may have (as for render)")
      ->type_name("N")
      ->check(CLI::Range(std::int64_t{1}, kLargestMaxPixels).description(""));
  app->footer(
      "\nEach job's first frame is rendered, nowhere, on every chosen device: the driver "
      "compiles its\nkernels into its cache (PoCL: ~/.cache/pocl, $POCL_CACHE_DIR) and "
      "noisefarm keeps the built\nprograms in its own ($NOISEFARM_CACHE_DIR). A render of the "
      "same job and frame size on the\nsame device and driver then skips every compile (the "
      "default fire: 6-10 s cold, 0.2 s warm).\nRuns at once on one machine take turns: the "
      "first compiles, the others find its work.\n"
      "Examples:\n"
      "  noisefarm warm examples/fire.toml examples/clouds.toml\n"
      "  noisefarm --devices cpu warm --set output.width=3840 --set output.height=2160 job.toml\n"
      "  noisefarm farm slurm job.toml --chunks 8   # its tasks warm their node first");
  return {app, [files, options, &global] {
            // Every job is checked before any device is opened.
            std::vector<Job> jobs;
            if (files->empty()) jobs.push_back(options->load(false));
            for (const std::string& file : *files) {
              JobOptions one = *options;
              one.file = file;
              jobs.push_back(one.load(false));
            }
            for (const Device& device : global.openChosenDevices()) {
              for (const Job& job : jobs) {
                const double seconds = warmJob(device, job);
                if (!global.quiet) {
                  fmt::print("warmed {} on {} in {:.2f} s\n", printable(job.source),
                             device.info().id, seconds);
                }
              }
            }
            return 0;
          }};
}

}  // namespace noisefarm::cli
