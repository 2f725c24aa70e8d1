// Loading a job from the command line: file or built-in default, `--set` and `--frames`.
#include "commands/job_options.h"

namespace noisefarm::cli {

void JobOptions::addTo(CLI::App& app) {
  app.add_option("job", file, "job file (TOML); default: the built-in default job")
      ->type_name("JOB.toml");
  app.add_option("--set", overrides, "override a job key, repeatable")->type_name("KEY=VALUE");
  app.add_option("--frames", frames, "frames to render, e.g. 1-48, 1001-1100x2, 1,5,10-20")
      ->type_name("SPEC");
}

Job JobOptions::load() const {
  std::vector<std::string> all = overrides;
  if (!frames.empty()) all.push_back("output.frames=\"" + frames + "\"");
  Job job =
      file.empty() ? parseJob(defaultJobText(), "<built-in default>", all) : loadJob(file, all);
  checkOutputLocation(job);
  return job;
}

}  // namespace noisefarm::cli
