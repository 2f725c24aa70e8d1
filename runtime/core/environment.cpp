// SPDX-License-Identifier: Apache-2.0
// The environment variables and files of noisefarm/environment.h.
#include "noisefarm/environment.h"

#include <fmt/format.h>

#include <sstream>

namespace noisefarm {

Span<const EnvironmentEntry> environmentVariables() {
  static constexpr EnvironmentEntry kVariables[] = {
      {"NOISEFARM_CACHE_DIR",
       "folder of the cache of built OpenCL programs (\"off\": none); default "
       "$XDG_CACHE_HOME/noisefarm, else ~/.cache/noisefarm"},
      {"NOISEFARM_CACHE_MIB",
       "size the program cache is kept under, in MiB (default 256; 0: no cache)"},
      {"NOISEFARM_FFMPEG",
       "the ffmpeg program that encodes GIF and MP4 previews (default: ffmpeg "
       "on PATH)"},
      {"SOURCE_DATE_EPOCH",
       "seconds since 1970 written as every EXR's capDate, so that a job rendered twice gives "
       "identical files"},
      {"USER", "written as every EXR's owner"},
      {"XDG_CACHE_HOME, HOME", "where the program cache is when NOISEFARM_CACHE_DIR is not set"},
      {"NOISEFARM_DEVICE_FORM",
       "auto (default) | gpu | cpu: render every device in a discrete GPU's or a CPU's form, to "
       "test one on the other"},
      {"NOISEFARM_MAX_ALLOCATION_MIB, NOISEFARM_DEVICE_MEMORY_MIB",
       "lower each device's largest allocation and its memory, to see how a job fares on a "
       "smaller device"},
      {"NOISEFARM_KERNEL_DIR",
       "read the OpenCL C kernels from this folder instead of those built in (kernel "
       "development)"},
      {"NOISEFARM_FAULT",
       "inject OpenCL faults, e.g. enqueue:3 (the tests of fault handling; never on a farm)"},
      {"OCIO",
       "the OpenColorIO config (config.ocio) that output.colorspace, preview.display and "
       "preview.view name colour spaces, displays and views of"},
      {"OCL_ICD_VENDORS", "where the OpenCL ICD loader looks for drivers (ocl-icd's own)"},
  };
  return kVariables;
}

Span<const EnvironmentEntry> keptFiles() {
  static constexpr EnvironmentEntry kFiles[] = {
      {"$NOISEFARM_CACHE_DIR/programs/",
       "built OpenCL programs, one file per program, device and driver; checked on every read, "
       "safe to delete"},
      {".FRAME.nftmp-XXXXXX",
       "a frame being written, beside its final name FRAME: renamed over it once whole; one a "
       "crash left is removed by the next run of the sequence"},
      {".SEQUENCE.nflock",
       "beside the frames (SEQUENCE: output.path without its frame number): the frames each "
       "run is rendering, so that runs of one sequence share it and never render a frame twice"},
  };
  return kFiles;
}

std::string entriesText(Span<const EnvironmentEntry> entries, std::size_t width) {
  std::string text;
  for (const EnvironmentEntry& entry : entries) {
    text += fmt::format("  {}\n", entry.name);
    std::istringstream words(entry.meaning);
    std::string line = "      ";
    for (std::string word; words >> word;) {
      if (line.size() + word.size() + 1 > width && line.size() > 6) {
        text += line + "\n";
        line = "      ";
      }
      line += (line.size() > 6 ? " " : "") + word;
    }
    text += line + "\n";
  }
  return text;
}

}  // namespace noisefarm
