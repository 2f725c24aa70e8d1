// A rendered frame in host memory: linear-light RGBA floats, rows `pitch` pixels apart.
#pragma once

#include <cstddef>
#include <vector>

namespace noisefarm {

struct Image {
 public:
  int width = 0;
  int height = 0;
  int pitch = 0;  // pixels from one row to the next (>= width: device rows are padded)
  std::vector<float> rgba;
  // The noise-space gradient of the pattern, 4 floats a pixel laid out as `rgba`; empty unless
  // the job writes derivative channels.
  std::vector<float> gradients;
  // The pattern's value at each pixel, one float a pixel laid out as `rgba`; empty unless the
  // renderer was asked for them.
  std::vector<float> values;

  const float* pixel(int x, int y) const { return rgba.data() + offset(x, y); }
  const float* gradient(int x, int y) const { return gradients.data() + offset(x, y); }
  float value(int x, int y) const { return values[offset(x, y) / 4]; }

 private:
  std::size_t offset(int x, int y) const { return (static_cast<std::size_t>(y) * pitch + x) * 4; }
};

}  // namespace noisefarm
