// A linear-light RGB drawing surface for the figures `plot` and `analyze` write as PNG: points,
// lines and filled boxes, clipped to the canvas.
#pragma once

#include <array>

#include "noisefarm/frame_buffer.h"

namespace noisefarm::cli {

using Colour = std::array<float, 3>;  // linear light

class Canvas {
 public:
  Canvas(int width, int height, Colour background = {1.0f, 1.0f, 1.0f});

  int width() const { return image_.width; }
  int height() const { return image_.height; }
  const FrameBuffer& image() const { return image_; }

  void put(int x, int y, const Colour& colour);
  // The segment from (x0, y0) to (x1, y1), in enough steps to leave no gaps.
  void line(double x0, double y0, double x1, double y1, const Colour& colour);
  // Pixels x0 <= x < x1, y0 <= y < y1.
  void fill(int x0, int y0, int x1, int y1, const Colour& colour);
  // Draws only within x0 <= x < x1, y0 <= y < y1 from now on (a figure's panel).
  void clip(int x0, int y0, int x1, int y1);
  void unclip() { clip(0, 0, width(), height()); }

 private:
  FrameBuffer image_;
  std::array<int, 4> clip_{};  // x0, y0, x1, y1
};

}  // namespace noisefarm::cli
