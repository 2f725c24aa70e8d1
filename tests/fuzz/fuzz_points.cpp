// SPDX-License-Identifier: Apache-2.0
// libFuzzer target: any text as `noisefarm sample`'s points. It must be points (as many
// coordinates as the dimensions, each finite) or a JobError, never a crash or a report.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <string>

#include "commands/point_reader.h"
#include "noisefarm/error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  int dimensions = -1;
  try {
    const std::vector<double> points = noisefarm::cli::readPoints(in, dimensions);
    if (dimensions < 0 || dimensions > 4) std::abort();
    if (dimensions == 0 ? !points.empty() : points.size() % dimensions != 0) std::abort();
    for (double x : points) {
      if (!std::isfinite(x)) std::abort();
    }
  } catch (const noisefarm::JobError&) {
  }
  return 0;
}
