// The options `render` and `validate` share: a job file and overrides of its keys.
#pragma once

#include <string>
#include <vector>

#include "commands/commands.h"
#include "noisefarm/job.h"

namespace noisefarm::cli {

struct JobOptions {
  std::string file;  // empty: the built-in default job
  std::vector<std::string> overrides;
  std::string frames;
  std::string previews;  // --preview: "png,mp4,gif" or "none"

  void addTo(CLI::App& app);
  // Loads and validates the job, output location included; throws JobError.
  Job load() const;
};

}  // namespace noisefarm::cli
