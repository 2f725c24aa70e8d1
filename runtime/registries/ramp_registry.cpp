// SPDX-License-Identifier: Apache-2.0
// The built-in colour ramps and the validation of a job's own.
#include "noisefarm/ramp.h"

#include <fmt/format.h>

#include <map>

#include "noisefarm/error.h"

namespace noisefarm {
namespace {

// Linear-light RGB(A), premultiplied (what EXR holds; previews of colour ramps apply the sRGB
// curve, of grey none).
const std::map<std::string, Matrix>& builtInRamps() {
  static const std::map<std::string, Matrix> kRamps = {
      {"grey", {{0, 0, 0, 0}, {1, 1, 1, 1}}},
      // Premultiplied, alpha rising with heat, and HDR (above 1) in the white-hot core.
      {"fire",
       {{0, 0, 0, 0, 0},
        {0.12, 0.05, 0.003, 0, 0.2},
        {0.35, 0.5, 0.05, 0.003, 0.75},
        {0.6, 1.4, 0.4, 0.04, 1},
        {0.82, 2.4, 1.5, 0.35, 1},
        {1, 4, 3.4, 2.4, 1}}},
      // Premultiplied: thin cloud lets the background through, thick cloud is white.
      {"clouds",
       {{0, 0, 0, 0, 0},
        {0.3, 0, 0, 0, 0},
        {0.6, 0.5, 0.52, 0.56, 0.65},
        {0.85, 0.93, 0.94, 0.96, 1},
        {1, 1, 1, 1, 1}}},
      // Opaque: blue sky to white, for clouds without a background.
      {"sky",
       {{0, 0.05, 0.2, 0.65}, {0.45, 0.3, 0.5, 0.85}, {0.75, 0.85, 0.88, 0.95}, {1, 1, 1, 1}}},
      {"marble",
       {{0, 0.03, 0.03, 0.04},
        {0.35, 0.3, 0.3, 0.32},
        {0.7, 0.8, 0.79, 0.75},
        {1, 0.95, 0.94, 0.9}}},
      {"wood", {{0, 0.12, 0.04, 0.01}, {0.5, 0.35, 0.14, 0.04}, {1, 0.6, 0.32, 0.12}}},
      {"terrain",
       {{0, 0, 0.01, 0.1},
        {0.45, 0.02, 0.1, 0.35},
        {0.5, 0.6, 0.55, 0.3},
        {0.55, 0.05, 0.25, 0.03},
        {0.75, 0.2, 0.16, 0.12},
        {0.9, 0.5, 0.48, 0.46},
        {1, 1, 1, 1}}},
  };
  return kRamps;
}

}  // namespace

std::vector<std::string> rampNames() {
  std::vector<std::string> names = {"grey"};
  for (const auto& [name, stops] : builtInRamps()) {
    if (name != "grey") names.push_back(name);
  }
  return names;
}

Ramp makeRamp(const std::string& name, const Matrix& stops, const std::string& interpolation,
              double period, const KeyPlace& place) {
  const Matrix& rows = name == "custom" ? stops : builtInRamps().at(name);
  const std::string key = "ramp_stops";
  if (rows.size() < 2 || (rows[0].size() != 4 && rows[0].size() != 5)) {
    throw place.error(key,
                      "must have at least two rows [position, r, g, b] or [position, r, g, b, a]");
  }
  Ramp ramp;
  ramp.smooth = interpolation == "smooth";
  ramp.period = period;
  ramp.data = name == "grey";
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const std::vector<double>& row = rows[i];
    if (i > 0 && row[0] < rows[i - 1][0]) {
      throw place.error(key, fmt::format("positions must ascend: row {} is at {}, after {}", i + 1,
                                         row[0], rows[i - 1][0]));
    }
    ramp.stops.push_back({row[0], {row[1], row[2], row[3], row.size() == 5 ? row[4] : 1.0}});
  }
  if (ramp.stops.front().position != 0.0 || ramp.stops.back().position != 1.0) {
    throw place.error(key, "the first stop must be at position 0 and the last at 1");
  }
  return ramp;
}

void setBackground(Ramp& ramp, const Matrix& rows, const KeyPlace& place) {
  if (rows.size() > 2 || (!rows.empty() && rows[0].size() != 3)) {
    throw place.error("background",
                      "must be [] (none), [[r, g, b]] (one colour) or [[r, g, b], [r, g, b]] (the "
                      "top row's colour, then the bottom row's)");
  }
  ramp.background.clear();
  for (const std::vector<double>& row : rows) ramp.background.push_back({row[0], row[1], row[2]});
}

}  // namespace noisefarm
