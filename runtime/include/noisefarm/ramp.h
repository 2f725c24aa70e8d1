// SPDX-License-Identifier: Apache-2.0
// Colour ramps: what maps a pattern's value, its display range as 0..1, to linear-light RGBA.
#pragma once

#include <array>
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
  // Data, not colours (the grey ramp): a preview shows its values as codes, linearly, so that
  // the middle of the display range is mid grey; colour ramps' previews go through sRGB.
  bool data = false;
  // What the ramp's colours are composited over (premultiplied `over`): nothing (transparent),
  // one linear RGB colour, or a gradient from the frame's top row to its bottom row.
  std::vector<std::array<double, 3>> background;
};

// The built-in ramps' names, "grey" first.
std::vector<std::string> rampNames();

// The ramp that `name` (a built-in, or "custom" with `stops` as rows [position, r, g, b(, a)])
// and `interpolation` ("linear" | "smooth") describe, without a background. Throws JobError naming
// "ramp_stops" of `place` for bad stops.
Ramp makeRamp(const std::string& name, const Matrix& stops, const std::string& interpolation,
              double period, const KeyPlace& place);

// Checks `rows` as a ramp's background ([] | [[r, g, b]] | [[r, g, b], [r, g, b]], top first)
// and sets it. Throws JobError naming "background" of `place`.
void setBackground(Ramp& ramp, const Matrix& rows, const KeyPlace& place);

}  // namespace noisefarm
