// Canvas: pixels of an FrameBuffer, drawn one by one.
#include "commands/canvas.h"

#include <algorithm>
#include <cmath>

namespace noisefarm::cli {

Canvas::Canvas(int width, int height, Colour background) {
  image_.width = image_.pitch = width;
  image_.height = height;
  image_.rgba.assign(static_cast<std::size_t>(width) * height * 4, 1.0f);
  unclip();
  fill(0, 0, width, height, background);
}

void Canvas::put(int x, int y, const Colour& colour) {
  if (x < clip_[0] || y < clip_[1] || x >= clip_[2] || y >= clip_[3]) return;
  float* p = image_.rgba.data() + (static_cast<std::size_t>(y) * image_.pitch + x) * 4;
  std::copy(colour.begin(), colour.end(), p);
  p[3] = 1.0f;
}

void Canvas::line(double x0, double y0, double x1, double y1, const Colour& colour) {
  if (!std::isfinite(x0) || !std::isfinite(y0) || !std::isfinite(x1) || !std::isfinite(y1)) return;
  const int steps = static_cast<int>(std::ceil(std::max(std::fabs(x1 - x0), std::fabs(y1 - y0))));
  for (int k = 0; k <= steps; ++k) {
    const double t = steps > 0 ? static_cast<double>(k) / steps : 0.0;
    put(static_cast<int>(std::lround(x0 + t * (x1 - x0))),
        static_cast<int>(std::lround(y0 + t * (y1 - y0))), colour);
  }
}

void Canvas::fill(int x0, int y0, int x1, int y1, const Colour& colour) {
  for (int y = std::max(y0, clip_[1]); y < std::min(y1, clip_[3]); ++y) {
    for (int x = std::max(x0, clip_[0]); x < std::min(x1, clip_[2]); ++x) put(x, y, colour);
  }
}

void Canvas::clip(int x0, int y0, int x1, int y1) {
  clip_ = {std::max(x0, 0), std::max(y0, 0), std::min(x1, image_.width),
           std::min(y1, image_.height)};
}

}  // namespace noisefarm::cli
