// SPDX-License-Identifier: Apache-2.0
// Loading a job from the command line: file or built-in default, `--set` and `--frames`.
#include "commands/job_options.h"

#include "noisefarm/error.h"

#include <fmt/format.h>

#include <filesystem>
#include <map>
#include <sstream>

namespace noisefarm::cli {

CLI::Option* addSetOption(CLI::App& app, std::vector<std::string>& overrides,
                          const std::string& description) {
  return app.add_option("--set", overrides, description)
      ->type_name("KEY=VALUE")
      ->expected(1)
      ->allow_extra_args(false)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
}

void JobOptions::addTo(CLI::App& app) {
  app.add_option("job", file, "job file (TOML); default: the built-in default job")
      ->type_name("JOB.toml");
  addSetOption(app, overrides);
  app.add_option("--frames", frames,
                 "frames to render: N, A-B (or Blender's A..B), A-BxS or A-B:S (every S-th), and "
                 "comma lists of those, e.g. 1-48, 1001-1100x2, 1,5,10-20")
      ->type_name("SPEC");
  app.add_option("--start", start, "first frame (with --end; instead of --frames)")->type_name("N");
  app.add_option("--end", end, "last frame (with --start)")->type_name("N");
  app.add_option("--step", step, "every how many frames (with --start and --end; default 1)")
      ->type_name("S");
  app.add_option("--preview", previews,
                 "previews to write beside the frames: a comma-separated list of png, mp4, gif "
                 "(MP4 and GIF of sequences, where ffmpeg is installed), or none; default: all")
      ->type_name("LIST");
  app.add_flag("--fast", fast,
               fmt::format("encode frames faster, into slightly larger files: output.zip_level "
                           "= {} unless --set gives one",
                           kFastZipLevel));
  app.add_option("--max-pixels", limits.max_pixels,
                 fmt::format("the most pixels a frame or input image may have (a guard against "
                             "typos; default {}, at most {})",
                             kMaxPixels, kLargestMaxPixels))
      ->type_name("N")
      ->check(CLI::Range(std::int64_t{1}, kLargestMaxPixels).description(""));
}

std::string JobOptions::frameSpec() const {
  if (!start && !end && !step) return frames;
  if (!frames.empty()) {
    throw JobError("", "--frames", "give either --frames or --start/--end/--step, not both");
  }
  if (!start || !end) {
    throw JobError("", start ? "--end" : "--start",
                   "--start, --end and --step go together: give the first and last frame, e.g. "
                   "--start 1001 --end 1100");
  }
  if (step && *step < 1) throw JobError("", "--step", "must be an integer >= 1");
  return fmt::format("{}-{}x{}", *start, *end, step.value_or(1));
}

std::vector<std::string> JobOptions::jobArguments() const {
  std::vector<std::string> args;
  if (!file.empty()) args.push_back(std::filesystem::absolute(file).lexically_normal().string());
  for (const std::string& set : overrides) args.insert(args.end(), {"--set", set});
  if (limits.max_pixels != kMaxPixels) {
    args.insert(args.end(), {"--max-pixels", std::to_string(limits.max_pixels)});
  }
  return args;
}

std::vector<std::string> JobOptions::arguments(const Job& job) const {
  std::vector<std::string> args = jobArguments();
  if (fast) args.emplace_back("--fast");
  args.insert(args.end(), {"--frames", job.output.frames.spec()});
  if (!previews.empty()) args.insert(args.end(), {"--preview", previews});
  return args;
}

Job JobOptions::load(bool for_writing) const {
  // The preset first, so that the job's own --set wins over it.
  std::vector<std::string> all;
  if (fast) all.push_back(fmt::format("output.zip_level={}", kFastZipLevel));
  all.insert(all.end(), overrides.begin(), overrides.end());
  if (const std::string spec = frameSpec(); !spec.empty()) {
    all.push_back("output.frames=\"" + spec + "\"");
  }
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
    Job job = loadJob(file, all, limits);
    if (for_writing) checkOutputLocation(job);
    return job;
  }
  Job job = parseJob(defaultJobFor(all), "<built-in default>", all, {}, limits);
  if (for_writing) checkOutputLocation(job);
  return job;
}

FrameSet chunkOf(const FrameSet& frames, const std::string& chunk_text) {
  try {
    const ChunkSpec chunk = ChunkSpec::parse(chunk_text);
    return frames.chunk(chunk.index, chunk.count);
  } catch (const std::invalid_argument& error) {
    throw JobError("", "--chunk", error.what());
  }
}

}  // namespace noisefarm::cli
