// Colour ramps: what maps a pattern's value, its display range as 0..1, to linear-light RGBA.
#pragma once

#include <string>
#include <vector>

#include "noisefarm/schema.h"

namespace noisefarm {

struct RampStop {
  double position;  // in [0, 1], ascending along the ramp
  double rgba[4];   // linear RGB and alpha
};

struct Ramp {
  std::vector<RampStop> stops;  // at least two, the first at 0 and the last at 1
  bool smooth = false;          // smoothstep between stops instead of straight lines
  double period = 0;  // > 0: the ramp runs there and back every `period` of the value (rings)
};

// The built-in ramps' names, "grey" first.
std::vector<std::string> rampNames();

// The ramp that `name` (a built-in, or "custom" with `stops` as rows [position, r, g, b(, a)])
// and `interpolation` ("linear" | "smooth") describe. Throws JobError naming `prefix` +
// "ramp_stops" for bad stops.
Ramp makeRamp(const std::string& name, const Matrix& stops, const std::string& interpolation,
              double period, const std::string& prefix);

}  // namespace noisefarm
