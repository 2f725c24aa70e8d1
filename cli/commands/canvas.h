// SPDX-License-Identifier: Apache-2.0
// The drawing surface of the figures `plot` and `analyze` write as PNG, drawn by cairo:
// antialiased lines, boxes, dots and text (axes, ticks and legends), raster panels pixel by
// pixel, all clipped to the current panel.
#pragma once

#include <cairo.h>

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "noisefarm/frame_buffer.h"

namespace noisefarm::cli {

using Colour = std::array<float, 3>;  // linear light

class Canvas {
 public:
  enum class Anchor { kLeft, kCentre, kRight };

  Canvas(int width, int height, Colour background = {1.0f, 1.0f, 1.0f});
  Canvas(const Canvas&) = delete;
  Canvas& operator=(const Canvas&) = delete;
  ~Canvas();

  int width() const { return width_; }
  int height() const { return height_; }
  // The drawing as writePng takes it with PreviewTone{.srgb = false}: its 8-bit sRGB values.
  FrameBuffer image();

  void put(int x, int y, const Colour& colour);
  void line(double x0, double y0, double x1, double y1, const Colour& colour, double width = 1);
  // The box x0 <= x < x1, y0 <= y < y1.
  void fill(double x0, double y0, double x1, double y1, const Colour& colour);
  // Only its outline.
  void frame(double x0, double y0, double x1, double y1, const Colour& colour);
  void dot(double x, double y, double radius, const Colour& colour);
  // `text` in a sans-serif face `size` pixels high, its baseline at y, starting at, centred on
  // or ending at x; turned a quarter anticlockwise when `upright` (a y axis' label).
  void text(double x, double y, const std::string& text, Anchor anchor = Anchor::kLeft,
            double size = 12, const Colour& colour = {0.0f, 0.0f, 0.0f}, bool upright = false);
  // Draws only within x0 <= x < x1, y0 <= y < y1 from now on (a figure's panel).
  void clip(int x0, int y0, int x1, int y1);
  void unclip() { clip(0, 0, width(), height()); }

 private:
  // Between put()s the surface's pixels are written directly; cairo draws only after it is told.
  void drawing();

  int width_, height_;
  std::unique_ptr<cairo_surface_t, void (*)(cairo_surface_t*)> surface_;
  std::unique_ptr<cairo_t, void (*)(cairo_t*)> cairo_;
  std::array<int, 4> clip_{};  // x0, y0, x1, y1
  bool raw_ = false;           // pixels written since cairo last drew
};

// Round tick positions (1, 2 or 5 times a power of ten apart) within [lo, hi], about `count`.
std::vector<double> ticks(double lo, double hi, int count);

// A tick's label: as short as its step needs ("0.25", "-3", "1e-05").
std::string tickLabel(double value, double step);

}  // namespace noisefarm::cli
