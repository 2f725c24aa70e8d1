// SPDX-License-Identifier: Apache-2.0
// libFuzzer target: any text as a job file. It must be a validated job or a JobError/Error,
// never a crash, a hang or a sanitizer report; and a job that validates must survive the round
// trip through its canonical text (the text every frame stores) with the same hash, and
// generate its OpenCL source.
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <string_view>

#include "noisefarm/error.h"
#include "noisefarm/job.h"
#include "noisefarm/pattern.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  // Relative image paths resolve in a folder with nothing in it.
  const std::filesystem::path folder = std::filesystem::temp_directory_path() / "noisefarm-fuzz";
  noisefarm::Job job;
  try {
    job = noisefarm::parseJob(text, "fuzz.toml", {}, folder);
  } catch (const noisefarm::Error&) {
    return 0;  // refused with a message: what bad input should get
  }
  const noisefarm::Job again = noisefarm::parseJob(job.canonical, "canonical.toml", {}, folder);
  if (again.hash != job.hash || again.canonical != job.canonical) std::abort();
  (void)noisefarm::generatePatternSource(job.pattern.root, job.pattern.footprint(job.output),
                                         &job.pattern.ramp);
  return 0;
}
