// Loading a job from the command line: file or built-in default, `--set` and `--frames`.
#include "commands/job_options.h"

#include "noisefarm/error.h"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <sstream>

namespace noisefarm::cli {

void JobOptions::addTo(CLI::App& app) {
  app.add_option("job", file, "job file (TOML); default: the built-in default job")
      ->type_name("JOB.toml");
  app.add_option("--set", overrides, "override a job key, repeatable")->type_name("KEY=VALUE");
  app.add_option("--frames", frames, "frames to render, e.g. 1-48, 1001-1100x2, 1,5,10-20")
      ->type_name("SPEC");
  app.add_option("--preview", previews,
                 "previews to write beside the frames: a comma-separated list of png, mp4, gif "
                 "(MP4 and GIF of sequences, where ffmpeg is installed), or none; default: all")
      ->type_name("LIST");
}

Job JobOptions::load() const {
  std::vector<std::string> all = overrides;
  if (!frames.empty()) all.push_back("output.frames=\"" + frames + "\"");
  if (!previews.empty()) {
    std::map<std::string, bool> wanted = {{"png", false}, {"mp4", false}, {"gif", false}};
    std::stringstream list(previews);
    std::string name;
    while (std::getline(list, name, ',')) {
      if (name == "none" && previews == "none") continue;
      if (!wanted.contains(name)) {
        throw JobError("", "--preview",
                       fmt::format("'{}' is not a preview: give a comma-separated list of png | "
                                   "mp4 | gif, or none",
                                   name));
      }
      wanted[name] = true;
    }
    for (const auto& [format, on] : wanted) {
      all.push_back(fmt::format("preview.{}={}", format, on ? "true" : "false"));
    }
  }
  if (!file.empty()) {
    Job job = loadJob(file, all);
    checkOutputLocation(job);
    return job;
  }
  // Another pattern type than the default's fire starts from a pattern of its own.
  const bool own_type = std::any_of(overrides.begin(), overrides.end(), [](const std::string& set) {
    return set.starts_with("pattern.type=");
  });
  Job job =
      parseJob(own_type ? defaultJobWithoutPattern() : defaultJobText(), "<built-in default>", all);
  checkOutputLocation(job);
  return job;
}

}  // namespace noisefarm::cli
