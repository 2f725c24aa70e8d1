// SPDX-License-Identifier: Apache-2.0
// The options `render`, `validate` and `farm` share: a job file, overrides of its keys and the
// frames.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "commands/commands.h"
#include "noisefarm/job.h"

namespace noisefarm::cli {

// What --fast sets: ZIP deflated at level 1, lossless, 1.2-1.4x faster to encode than the
// default level for files 1-14% larger. PIZ, the preset until ZIP was deflated by libdeflate,
// is now slower than this and up to 2.4x larger; docs/performance.md has the figures.
inline constexpr const char* kFastZipLevel = "1";

// `--set KEY=VALUE`, repeatable, one value each time, so that a positional argument after it
// (`render --set a=1 job.toml`) stays a positional argument.
CLI::Option* addSetOption(CLI::App& app, std::vector<std::string>& overrides,
                          const std::string& description = "override a job key, repeatable");

// The I-th of N chunks of `frames` that `chunk_text` ("I/N", --chunk) names; throws JobError
// naming --chunk.
FrameSet chunkOf(const FrameSet& frames, const std::string& chunk_text);

struct JobOptions {
  std::string file;  // empty: the built-in default job
  std::vector<std::string> overrides;
  std::string frames;
  std::optional<std::int64_t> start, end, step;  // --start/--end/--step: another way to --frames
  std::string previews;                          // --preview: "png,mp4,gif" or "none"
  JobLimits limits;                              // --max-pixels
  bool fast = false;  // --fast: output.zip_level = kFastZipLevel unless --set says otherwise

  void addTo(CLI::App& app);
  // Loads and validates the job, and its output location unless it is loaded only to be
  // measured (`for_writing` false); throws JobError.
  Job load(bool for_writing = true) const;
  // The frame spec the options give, or empty for the job's own; throws JobError.
  std::string frameSpec() const;
  // These options as arguments of another noisefarm command (the job file's path absolute,
  // the frames `job`'s), for scripts that run it elsewhere.
  std::vector<std::string> arguments(const Job& job) const;
  // Those of them that make the job what it is (its file, --set and --max-pixels), which
  // `noisefarm warm` takes.
  std::vector<std::string> jobArguments() const;
};

}  // namespace noisefarm::cli
