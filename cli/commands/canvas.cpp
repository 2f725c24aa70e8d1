// SPDX-License-Identifier: Apache-2.0
// Canvas: a cairo image surface, drawn in sRGB (cairo does no colour management: the linear
// colours are encoded first), read back as 8-bit sRGB values.
#include "commands/canvas.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace noisefarm::cli {
namespace {

double encoded(float linear) {
  const double c = std::clamp(static_cast<double>(linear), 0.0, 1.0);
  return c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1 / 2.4) - 0.055;
}

void setColour(cairo_t* cairo, const Colour& colour) {
  cairo_set_source_rgb(cairo, encoded(colour[0]), encoded(colour[1]), encoded(colour[2]));
}

}  // namespace

Canvas::Canvas(int width, int height, Colour background)
    : width_(width),
      height_(height),
      surface_(cairo_image_surface_create(CAIRO_FORMAT_RGB24, width, height),
               cairo_surface_destroy),
      cairo_(cairo_create(surface_.get()), cairo_destroy) {
  unclip();
  fill(0, 0, width, height, background);
  cairo_select_font_face(cairo_.get(), "sans-serif", CAIRO_FONT_SLANT_NORMAL,
                         CAIRO_FONT_WEIGHT_NORMAL);
}

Canvas::~Canvas() = default;

void Canvas::drawing() {
  if (raw_) cairo_surface_mark_dirty(surface_.get());
  raw_ = false;
}

FrameBuffer Canvas::image() {
  drawing();
  cairo_surface_flush(surface_.get());
  const unsigned char* data = cairo_image_surface_get_data(surface_.get());
  const int stride = cairo_image_surface_get_stride(surface_.get());
  FrameBuffer image;
  image.width = image.pitch = width_;
  image.height = height_;
  image.rgba.assign(static_cast<std::size_t>(width_) * height_ * 4, 1.0f);
  for (int y = 0; y < height_; ++y) {
    const auto* row =
        reinterpret_cast<const std::uint32_t*>(data + static_cast<std::ptrdiff_t>(y) * stride);
    for (int x = 0; x < width_; ++x) {
      float* p = image.rgba.data() + (static_cast<std::size_t>(y) * width_ + x) * 4;
      for (int c = 0; c < 3; ++c)
        p[c] = static_cast<float>((row[x] >> (16 - 8 * c)) & 0xffu) / 255.0f;
    }
  }
  return image;
}

void Canvas::put(int x, int y, const Colour& colour) {
  if (x < clip_[0] || y < clip_[1] || x >= clip_[2] || y >= clip_[3]) return;
  if (!raw_) cairo_surface_flush(surface_.get());
  raw_ = true;
  unsigned char* data = cairo_image_surface_get_data(surface_.get());
  auto* pixel = reinterpret_cast<std::uint32_t*>(
      data + static_cast<std::ptrdiff_t>(y) * cairo_image_surface_get_stride(surface_.get()));
  std::uint32_t rgb = 0;
  for (const float c : colour)
    rgb = rgb << 8 | static_cast<std::uint32_t>(std::lround(255 * encoded(c)));
  pixel[x] = rgb;
}

void Canvas::line(double x0, double y0, double x1, double y1, const Colour& colour, double width) {
  if (!std::isfinite(x0) || !std::isfinite(y0) || !std::isfinite(x1) || !std::isfinite(y1)) return;
  drawing();
  cairo_t* c = cairo_.get();
  setColour(c, colour);
  cairo_set_line_width(c, width);
  // Pixel centres, so that a 1-pixel line along an axis covers one row of pixels.
  cairo_move_to(c, x0 + 0.5, y0 + 0.5);
  cairo_line_to(c, x1 + 0.5, y1 + 0.5);
  cairo_stroke(c);
}

void Canvas::fill(double x0, double y0, double x1, double y1, const Colour& colour) {
  drawing();
  cairo_t* c = cairo_.get();
  setColour(c, colour);
  cairo_rectangle(c, x0, y0, x1 - x0, y1 - y0);
  cairo_fill(c);
}

void Canvas::frame(double x0, double y0, double x1, double y1, const Colour& colour) {
  drawing();
  cairo_t* c = cairo_.get();
  setColour(c, colour);
  cairo_set_line_width(c, 1);
  cairo_rectangle(c, x0 + 0.5, y0 + 0.5, x1 - x0 - 1, y1 - y0 - 1);
  cairo_stroke(c);
}

void Canvas::dot(double x, double y, double radius, const Colour& colour) {
  if (!std::isfinite(x) || !std::isfinite(y)) return;
  drawing();
  cairo_t* c = cairo_.get();
  setColour(c, colour);
  cairo_arc(c, x + 0.5, y + 0.5, radius, 0, 2 * M_PI);
  cairo_fill(c);
}

void Canvas::text(double x, double y, const std::string& text, Anchor anchor, double size,
                  const Colour& colour, bool upright) {
  drawing();
  cairo_t* c = cairo_.get();
  cairo_set_font_size(c, size);
  cairo_text_extents_t extents;
  cairo_text_extents(c, text.c_str(), &extents);
  const double shift = anchor == Anchor::kLeft     ? 0.0
                       : anchor == Anchor::kCentre ? -extents.x_advance / 2
                                                   : -extents.x_advance;
  cairo_save(c);
  cairo_translate(c, x, y);
  if (upright) cairo_rotate(c, -M_PI / 2);
  setColour(c, colour);
  cairo_move_to(c, shift, 0);
  cairo_show_text(c, text.c_str());
  cairo_restore(c);
}

void Canvas::clip(int x0, int y0, int x1, int y1) {
  clip_ = {std::max(x0, 0), std::max(y0, 0), std::min(x1, width_), std::min(y1, height_)};
  drawing();
  cairo_t* c = cairo_.get();
  cairo_reset_clip(c);
  cairo_rectangle(c, clip_[0], clip_[1], clip_[2] - clip_[0], clip_[3] - clip_[1]);
  cairo_clip(c);
}

std::vector<double> ticks(double lo, double hi, int count) {
  if (!(hi > lo) || !std::isfinite(lo) || !std::isfinite(hi)) return {};
  const double rough = (hi - lo) / std::max(1, count);
  const double decade = std::pow(10.0, std::floor(std::log10(rough)));
  double step = decade;
  for (const double multiple : {1.0, 2.0, 5.0, 10.0}) {
    step = multiple * decade;
    if (step >= rough) break;
  }
  std::vector<double> positions;
  for (double k = std::ceil(lo / step); k * step <= hi + 1e-9 * step; ++k) {
    positions.push_back(k * step == 0 ? 0.0 : k * step);  // no "-0"
  }
  return positions;
}

std::string tickLabel(double value, double step) {
  if (value == 0) return "0";
  const double magnitude = std::max(std::fabs(value), step);
  if (magnitude >= 1e5 || magnitude < 1e-3) return fmt::format("{:.0e}", value);
  const int decimals = std::max(0, static_cast<int>(std::ceil(-std::log10(step) - 1e-9)));
  return fmt::format("{:.{}f}", value, decimals);
}

}  // namespace noisefarm::cli
