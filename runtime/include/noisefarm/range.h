// SPDX-License-Identifier: Apache-2.0
// The interval a pattern's values lie in, as every registry states it.
#pragma once

namespace noisefarm {

// The values a noise (or a fractal, function or material of it) can take, as documented: a
// bound where one is known, else measured over 10^6 random points and checked by its tests.
struct Range {
  float min = -1.0f;
  float max = 1.0f;
};

}  // namespace noisefarm
