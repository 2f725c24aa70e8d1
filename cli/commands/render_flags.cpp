// SPDX-License-Identifier: Apache-2.0
// `render`'s flags and their help.
#include "commands/render_flags.h"

namespace noisefarm::cli {

void RenderFlags::addTo(CLI::App& app) {
  app.add_flag("--csv", csv,
               "Also write each frame's values as text beside it (.csv): \"x,value\" lines for "
               "a one-row frame (a 1D signal), else a row of values per line");
  app.add_option("--output", output,
                 "files: write frames and previews; none: render and read back only (for "
                 "measuring)")
      ->check(CLI::IsMember({"files", "none"}));
  app.add_option("--stats", stats_path,
                 "write a JSON summary: per device frames, busy, kernel, read-back and idle "
                 "seconds; the writers' seconds; wall time")
      ->type_name("FILE");
  app.add_option("--max-tile", max_tile,
                 "render frames in bands of at most this many pixels (the result is identical; "
                 "frames larger than a device allocates are banded anyway)")
      ->type_name("PIXELS")
      ->check(CLI::PositiveNumber);
  app.add_option("--chunk", chunk_text,
                 "render only the I-th of N contiguous, near-equal chunks of the frames (a farm "
                 "task's share; the last chunk ends on the last frame)")
      ->type_name("I/N");
  app.add_flag("--resume", resume,
               "skip frames already written whole by this job (read back and checked against "
               "the job's hash); render missing, truncated, foreign or stale ones");
  app.add_option("--max-memory", max_memory_mib,
                 "host memory the frames in flight may take (default: what is available); a "
                 "job that needs more is refused before rendering")
      ->type_name("MIB")
      ->check(CLI::PositiveNumber);
  app.add_option("--writers", writers,
                 "threads encoding and writing frames, each its own file (default: one per "
                 "hardware thread, at most 8)")
      ->type_name("N")
      ->check(CLI::Range(1, 256).description(""));
  app.add_flag("--alf-progress", alf_progress,
               "also print ALF_PROGRESS NN% lines, for Tractor (and never a progress bar)");
}

}  // namespace noisefarm::cli
