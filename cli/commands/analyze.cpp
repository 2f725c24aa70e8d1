// SPDX-License-Identifier: Apache-2.0
// `noisefarm analyze`: measures a job's pattern (a noise, a fractal, a material) or rendered EXR
// frames, prints the figures as a table, JSON or a Markdown row, and draws them into a PNG with
// axes, ticks and legends.
#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <functional>
#include <limits>
#include <nlohmann/json.hpp>
#include <numeric>
#include <optional>

#include "commands/canvas.h"
#include "commands/commands.h"
#include "commands/job_options.h"
#include "noisefarm/analysis.h"
#include "noisefarm/error.h"
#include "noisefarm/output.h"
#include "noisefarm/render_session.h"
#include "noisefarm/renderer.h"

namespace noisefarm::cli {
namespace {

// At most this many values are kept at once (1 GiB of floats): frames x pixels.
constexpr std::int64_t kMaxAnalysedValues = std::int64_t{1} << 28;

struct AnalyzeOptions {
  std::vector<std::string> inputs;
  JobOptions job;  // file, --set, --frames and --max-pixels
  std::string noise;
  std::string channel = "y";
  int bins = 64;
  std::uint64_t max_memory_mib = 0;  // 0: what is available
  std::vector<double> fit;
  std::string format = "table";
  std::string figure = "analysis.png";
};

// What is analysed: a job's frames or EXR files, validated.
struct Subject {
  std::string label;
  std::optional<Job> job;
  std::vector<std::int64_t> frames;  // of the job
  std::vector<std::string> files;    // EXR frames, in order
  FrameBuffer first_file;            // the first of them, read to learn the size
  int width = 0, height = 0;
  bool rows_independent = false;
  bool tileable = true;             // whether a seam measure means anything
  std::optional<Range> documented;  // the job's documented range
};

bool isExr(const std::string& path) {
  std::string extension = std::filesystem::path(path).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension == ".exr";
}

bool hasPeriod(const PatternNode& node) {
  if (node.noise.noise != nullptr &&
      std::any_of(node.noise.period.begin(), node.noise.period.end(), [](int p) { return p; })) {
    return true;
  }
  return std::any_of(node.children.begin(), node.children.end(), hasPeriod);
}

Subject subjectOf(AnalyzeOptions& options) {
  Subject subject;
  const bool files = !options.inputs.empty() && isExr(options.inputs.front());
  if (files) {
    for (const std::string& input : options.inputs) {
      if (!isExr(input)) {
        throw JobError("", input, "give either one job file or EXR frames, not both");
      }
    }
    if (!options.job.overrides.empty() || !options.noise.empty() ||
        !options.job.frameSpec().empty()) {
      throw JobError("", "--set", "--set, --noise and --frames apply to a job, not to EXR files");
    }
    subject.files = options.inputs;
    subject.label = options.inputs.size() == 1
                        ? options.inputs.front()
                        : fmt::format("{} .. {} ({} files)", options.inputs.front(),
                                      options.inputs.back(), options.inputs.size());
    // The size from the first file; the others must match it (checked as they are read).
    subject.first_file = readExr(options.inputs.front(), options.job.limits.max_pixels);
    subject.width = subject.first_file.width;
    subject.height = subject.first_file.height;
    subject.rows_independent = subject.height == 1;
    return subject;
  }
  if (options.inputs.size() > 1) {
    throw JobError("", options.inputs[1], "give one job file (or EXR frames)");
  }
  if (!options.inputs.empty()) options.job.file = options.inputs.front();
  if (!options.noise.empty()) {
    // Two frames of the noise drifting slowly, so that frame to frame measures its coherence;
    // the user's --set come after, and win.
    options.job.overrides.insert(
        options.job.overrides.begin(),
        {fmt::format("pattern.type=\"{}\"", options.noise), "output.frames=\"1-2\"",
         "pattern.seed=1", "pattern.velocity=[0.25, 0.0, 0.5]"});
  }
  Job job = options.job.load(/*for_writing=*/false);
  const std::vector<std::int64_t>& all = job.output.frames.frames();
  if (!options.job.frameSpec().empty() || all.size() <= 2) {
    subject.frames = all;
  } else {
    subject.frames = {all[0], all[1]};  // enough for the temporal coherence
  }
  subject.width = job.output.width;
  subject.height = job.output.height;
  subject.rows_independent = job.pattern.root.dimensions() == 1 || job.output.height == 1;
  subject.tileable = hasPeriod(job.pattern.root) || job.pattern.root.wholeImage();
  subject.documented = job.pattern.root.range(job.pattern.footprint(job.output));
  subject.label = options.noise.empty() ? job.source : options.noise;
  subject.job = std::move(job);
  return subject;
}

// The chosen channel of an EXR frame: luminance (Rec. 709) or one of R, G, B, A.
std::vector<float> channelOf(const FrameBuffer& image, const std::string& channel) {
  std::vector<float> values(static_cast<std::size_t>(image.width) * image.height);
  const int index = channel == "r" ? 0 : channel == "g" ? 1 : channel == "b" ? 2 : 3;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const float* p = image.pixel(x, y);
      values[static_cast<std::size_t>(y) * image.width + x] =
          channel == "y" ? 0.2126f * p[0] + 0.7152f * p[1] + 0.0722f * p[2] : p[index];
    }
  }
  return values;
}

// ---- Printing -------------------------------------------------------------------------------

std::optional<double> finite(double v) {
  return std::isfinite(v) ? std::optional<double>(v) : std::nullopt;
}

struct Coherence {
  double mean = 0, min = 0;
};
std::optional<Coherence> coherenceOf(const Analysis& a) {
  std::vector<double> r;
  for (double c : a.temporal_correlation) {
    if (std::isfinite(c)) r.push_back(c);
  }
  if (r.empty()) return std::nullopt;
  return Coherence{std::accumulate(r.begin(), r.end(), 0.0) / static_cast<double>(r.size()),
                   *std::min_element(r.begin(), r.end())};
}

nlohmann::json toJson(const Subject& subject, const Analysis& a) {
  using nlohmann::json;
  auto optional = [](const std::optional<double>& v) { return v ? json(*v) : json(nullptr); };
  json out;
  out["source"] = subject.label;
  out["width"] = a.width;
  out["height"] = a.height;
  out["frames"] = subject.job ? json(subject.frames) : json(subject.files);
  out["samples"] = a.samples;
  out["non_finite"] = a.non_finite;
  out["range"] = {{"min", a.min}, {"max", a.max}};
  out["documented_range"] =
      subject.documented ? json{{"min", subject.documented->min}, {"max", subject.documented->max}}
                         : json(nullptr);
  out["mean"] = a.mean;
  out["variance"] = a.variance;
  out["std_dev"] = std::sqrt(a.variance);
  out["histogram"] = {
      {"min", a.histogram.min}, {"max", a.histogram.max}, {"counts", a.histogram.counts}};
  const RadialSpectrum& s = a.spectrum;
  out["spectrum"] = {
      {"frequency", s.frequency},           {"density", s.density},
      {"peak_frequency", s.peak_frequency}, {"fit_range", s.fit_range},
      {"slope", optional(finite(s.slope))}, {"intercept", optional(finite(s.intercept))}};
  out["anisotropy"] = optional(a.anisotropy);
  json seams = nullptr;
  if (subject.tileable && (a.seam_x || a.seam_y)) {
    seams = {{"x", optional(a.seam_x)}, {"y", optional(a.seam_y)}};
  }
  out["seam"] = seams;
  json temporal = nullptr;
  if (!a.temporal_correlation.empty()) {
    json pairs = json::array();
    for (double c : a.temporal_correlation) pairs.push_back(optional(finite(c)));
    const std::optional<Coherence> c = coherenceOf(a);
    temporal = {{"pairs", pairs},
                {"mean", c ? json(c->mean) : json(nullptr)},
                {"min", c ? json(c->min) : json(nullptr)}};
  }
  out["temporal_correlation"] = temporal;
  return out;
}

// A number with `digits` significant digits and a true minus sign, for the Markdown row.
std::string number(double v, int digits = 3) {
  if (!std::isfinite(v)) return "—";
  std::string text = fmt::format("{:.{}g}", v, digits);
  if (text == "-0") text = "0";
  if (text.starts_with('-')) text = "−" + text.substr(1);
  return text;
}

void printMarkdown(const Subject& subject, const Analysis& a) {
  const RadialSpectrum& s = a.spectrum;
  std::string seams = "—";
  if (subject.tileable && a.seam_x) {
    seams =
        a.seam_y ? fmt::format("{}, {}", number(*a.seam_x), number(*a.seam_y)) : number(*a.seam_x);
  }
  const std::optional<Coherence> coherence = coherenceOf(a);
  fmt::print(
      "| range | mean | std. dev. | spectrum peak | slope (fitted over) | anisotropy | "
      "seams (x, y) | frame to frame |\n");
  fmt::print("|---|---|---|---|---|---|---|---|\n");
  fmt::print("| {}..{} | {} | {} | {} | {} ({}–{}) | {} | {} | {} |\n", number(a.min),
             number(a.max), number(std::fabs(a.mean) < 5e-4 ? 0.0 : a.mean, 2),
             number(std::sqrt(a.variance)), number(s.peak_frequency), number(s.slope),
             number(s.fit_range[0]), number(s.fit_range[1]),
             a.anisotropy ? number(*a.anisotropy) : "—", seams,
             coherence ? number(coherence->mean, 4) : "—");
}

// The histogram as a line of block characters, at most `width` wide: each the mean count of
// the bins it covers (a sum would favour the characters that happen to cover one more).
std::string sparkline(const Histogram& histogram, std::size_t width) {
  static const char* const kBlocks[] = {" ", "▁", "▂", "▃", "▄", "▅", "▆", "▇", "█"};
  const std::vector<std::int64_t>& counts = histogram.counts;
  std::vector<double> sum(std::min(width, counts.size()), 0.0), bins(sum.size(), 0.0);
  for (std::size_t i = 0; i < counts.size(); ++i) {
    sum[i * sum.size() / counts.size()] += static_cast<double>(counts[i]);
    bins[i * sum.size() / counts.size()] += 1;
  }
  for (std::size_t c = 0; c < sum.size(); ++c) sum[c] /= bins[c];
  const double top = *std::max_element(sum.begin(), sum.end());
  std::string line;
  for (double m : sum) line += kBlocks[top > 0 ? std::lround(8.0 * m / top) : 0];
  return line;
}

void printTable(const Subject& subject, const Analysis& a) {
  const RadialSpectrum& s = a.spectrum;
  fmt::print("{}: {}x{}, {} frame{}\n", subject.label, a.width, a.height, a.frames,
             a.frames == 1 ? "" : "s");
  fmt::print("  {:<14}{}", "values", a.samples);
  if (a.non_finite) fmt::print(" (and {} not finite, left out)", a.non_finite);
  fmt::print("\n  {:<14}{:.6g} .. {:.6g}", "range", a.min, a.max);
  if (subject.documented) {
    fmt::print("   (documented {:.6g} .. {:.6g})", subject.documented->min,
               subject.documented->max);
  }
  fmt::print("\n  {:<14}{:.6g}\n", "mean", a.mean);
  fmt::print("  {:<14}{:.6g}   (std. dev. {:.6g})\n", "variance", a.variance,
             std::sqrt(a.variance));
  fmt::print("  {:<14}|{}|  {:.3g} .. {:.3g}, {} bins\n", "histogram", sparkline(a.histogram, 48),
             a.histogram.min, a.histogram.max, a.histogram.counts.size());
  fmt::print("  {:<14}peak at {:.4g} cycles/pixel; log-log slope {:.4g} over {:.4g} .. {:.4g}\n",
             "spectrum", s.peak_frequency, s.slope, s.fit_range[0], s.fit_range[1]);
  if (a.anisotropy) {
    fmt::print("  {:<14}{:.4g}   (power on the axes / on the diagonals; 1: isotropic)\n",
               "anisotropy", *a.anisotropy);
  }
  if (subject.tileable && a.seam_x) {
    fmt::print("  {:<14}x {:.4g}", "seams", *a.seam_x);
    if (a.seam_y) fmt::print(", y {:.4g}", *a.seam_y);
    fmt::print("   (difference across the wrap / between neighbours; about 1: tiles)\n");
  }
  if (const std::optional<Coherence> c = coherenceOf(a)) {
    fmt::print("  {:<14}correlation {:.5g} (lowest {:.5g}) over {} pair{} of frames\n", "temporal",
               c->mean, c->min, a.temporal_correlation.size(),
               a.temporal_correlation.size() == 1 ? "" : "s");
  }
}

// ---- The figure -----------------------------------------------------------------------------

// Each panel's data area, with room for its title above, tick labels left and below, and its
// axis label below those.
constexpr int kPanelWidth = 400, kPanelHeight = 300;
constexpr int kLeft = 64, kTop = 30, kRight = 20, kBottom = 44;
constexpr Colour kInk = {0.02f, 0.05f, 0.25f}, kFit = {0.7f, 0.04f, 0.02f};
constexpr Colour kGrid = {0.82f, 0.82f, 0.82f}, kBand = {1.0f, 0.93f, 0.7f};
constexpr Colour kPanel = {0.96f, 0.96f, 0.96f}, kAxis = {0.3f, 0.3f, 0.3f};
constexpr Colour kLabel = {0.03f, 0.03f, 0.03f};

struct Panel {
  int x, y;  // the data area's top-left corner on the canvas
  int right() const { return x + kPanelWidth; }
  int bottom() const { return y + kPanelHeight; }
};

float grey(double t) {  // t in [0, 1] shown evenly spaced in 8-bit sRGB
  const double c = std::clamp(t, 0.0, 1.0);
  return static_cast<float>(c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4));
}

// One axis of a panel: where a value lies along it, its ticks and labels, and its name.
struct Axis {
  double lo, hi;
  bool log = false;  // decades: lo and hi are log10 of the ends
  std::string label;
};

// A tick's label on a log axis: 10^k as a plain number where short, else 1e-05.
std::string decadeLabel(double exponent) {
  const int k = static_cast<int>(std::lround(exponent));
  if (k >= -3 && k <= 4) return fmt::format("{:g}", std::pow(10.0, k));
  return fmt::format("1e{}", k);
}

// The ticks of `axis` (decades on a log axis, about `count` round numbers otherwise) with their
// labels, at positions lo..hi of the axis' own values (log10 of them on a log axis).
std::vector<std::pair<double, std::string>> axisTicks(const Axis& axis, int count) {
  std::vector<std::pair<double, std::string>> result;
  if (axis.log) {
    for (double k = std::ceil(axis.lo - 1e-9); k <= axis.hi + 1e-9; ++k) {
      result.emplace_back(k, decadeLabel(k));
    }
    return result;
  }
  const std::vector<double> at = ticks(axis.lo, axis.hi, count);
  const double step = at.size() > 1 ? at[1] - at[0] : 1.0;
  for (const double v : at) result.emplace_back(v, tickLabel(v, step));
  return result;
}

// The panel's title, its frame, and the ticks, labels and grid lines of its x and y axes.
void drawAxes(Canvas& canvas, Panel panel, const std::string& title, const Axis& x, const Axis& y,
              bool grid) {
  canvas.text(panel.x, panel.y - 10, title, Canvas::Anchor::kLeft, 12, {0.0f, 0.0f, 0.0f});
  for (const auto& [at, label] : axisTicks(x, 5)) {
    const double column = panel.x + (at - x.lo) / (x.hi - x.lo) * (kPanelWidth - 1);
    if (grid) canvas.line(column, panel.y, column, panel.bottom() - 1, kGrid);
    canvas.line(column, panel.bottom(), column, panel.bottom() + 4, kAxis);
    canvas.text(column, panel.bottom() + 17, label, Canvas::Anchor::kCentre, 11, kLabel);
  }
  for (const auto& [at, label] : axisTicks(y, 5)) {
    const double row = panel.y + (y.hi - at) / (y.hi - y.lo) * (kPanelHeight - 1);
    if (grid) canvas.line(panel.x, row, panel.right() - 1, row, kGrid);
    canvas.line(panel.x - 5, row, panel.x - 1, row, kAxis);
    canvas.text(panel.x - 8, row + 4, label, Canvas::Anchor::kRight, 11, kLabel);
  }
  canvas.frame(panel.x - 1, panel.y - 1, panel.right() + 1, panel.bottom() + 1, kAxis);
  canvas.text(panel.x + kPanelWidth / 2.0, panel.bottom() + 36, x.label, Canvas::Anchor::kCentre,
              12, kLabel);
  canvas.text(panel.x - 48, panel.y + kPanelHeight / 2.0, y.label, Canvas::Anchor::kCentre, 12,
              kLabel, true);
}

// A legend's entries in the panel's top right corner: a swatch drawn by `swatch` at (x, y)
// and its text.
void drawLegend(
    Canvas& canvas, Panel panel,
    const std::vector<std::pair<std::function<void(double, double)>, std::string>>& entries) {
  const double x = panel.right() - 150;
  canvas.fill(x - 6, panel.y + 4, panel.right() - 4,
              panel.y + 10 + 16.0 * static_cast<double>(entries.size()), {1.0f, 1.0f, 1.0f});
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const double y = panel.y + 18 + 16.0 * static_cast<double>(i);
    entries[i].first(x, y - 4);
    canvas.text(x + 26, y, entries[i].second, Canvas::Anchor::kLeft, 11, {0.0f, 0.0f, 0.0f});
  }
}

// The values of the first frame, min..max as black..white, fitted into the panel (box
// filtered where it shrinks), with pixel axes.
void drawFrame(Canvas& canvas, Panel panel, const Analysis& a) {
  const std::vector<float>& frame = a.first_frame;
  const int width = a.width, height = a.height;
  const double lo = a.min, hi = a.max;
  const double scale = std::min(static_cast<double>(kPanelWidth) / width,
                                static_cast<double>(kPanelHeight) / height);
  const int w = std::max(1, static_cast<int>(width * scale)),
            h = std::max(1, static_cast<int>(height * scale));
  const int ox = panel.x + (kPanelWidth - w) / 2, oy = panel.y + (kPanelHeight - h) / 2;
  canvas.fill(panel.x, panel.y, panel.right(), panel.bottom(), kPanel);
  canvas.clip(panel.x, panel.y, panel.right(), panel.bottom());
  for (int py = 0; py < h; ++py) {
    const int y0 = py * height / h, y1 = std::max(y0 + 1, (py + 1) * height / h);
    for (int px = 0; px < w; ++px) {
      const int x0 = px * width / w, x1 = std::max(x0 + 1, (px + 1) * width / w);
      double sum = 0;
      int count = 0;
      for (int y = y0; y < y1; ++y) {
        for (int x = x0; x < x1; ++x) {
          const float v = frame[static_cast<std::size_t>(y) * width + x];
          if (std::isfinite(v)) {
            sum += v;
            ++count;
          }
        }
      }
      const float g = grey(count && hi > lo ? (sum / count - lo) / (hi - lo) : 0.5);
      canvas.put(ox + px, oy + py, {g, g, g});
    }
  }
  canvas.unclip();
  canvas.text(
      panel.x, panel.y - 10,
      fmt::format("first frame, {} x {}: {:.4g} black .. {:.4g} white", width, height, lo, hi),
      Canvas::Anchor::kLeft, 12, {0.0f, 0.0f, 0.0f});
  for (const auto& [at, label] : axisTicks({0, static_cast<double>(width)}, 4)) {
    const double column = ox + at * scale;
    canvas.line(column, oy + h, column, oy + h + 4, kAxis);
    canvas.text(column, oy + h + 17, label, Canvas::Anchor::kCentre, 11, kLabel);
  }
  for (const auto& [at, label] : axisTicks({0, static_cast<double>(height)}, 4)) {
    const double row = oy + at * scale;
    canvas.line(ox - 5, row, ox - 1, row, kAxis);
    canvas.text(ox - 8, row + 4, label, Canvas::Anchor::kRight, 11, kLabel);
  }
  canvas.frame(ox - 1, oy - 1, ox + w + 1, oy + h + 1, kAxis);
  canvas.text(panel.x + kPanelWidth / 2.0, panel.bottom() + 36, "x (pixels)",
              Canvas::Anchor::kCentre, 12, kLabel);
}

void drawHistogram(Canvas& canvas, Panel panel, const Analysis& a) {
  canvas.fill(panel.x, panel.y, panel.right(), panel.bottom(), kPanel);
  const std::vector<std::int64_t>& counts = a.histogram.counts;
  const double top = static_cast<double>(*std::max_element(counts.begin(), counts.end()));
  const double samples = std::max<double>(1, static_cast<double>(a.samples));
  const int bins = static_cast<int>(counts.size());
  const double lo = a.histogram.min, hi = a.histogram.max > lo ? a.histogram.max : lo + 1;
  // Bars as the fraction of values in each bin, the tallest near the top.
  const double fraction_top = top / samples * 1.05;
  drawAxes(canvas, panel, fmt::format("histogram of values, {} bins; mean {:.4g}", bins, a.mean),
           {lo, hi, false, "value"}, {0, fraction_top, false, "fraction of values"}, true);
  canvas.clip(panel.x, panel.y, panel.right(), panel.bottom());
  for (int b = 0; b < bins; ++b) {
    const double x0 = panel.x + static_cast<double>(b) * kPanelWidth / bins;
    const double x1 = panel.x + static_cast<double>(b + 1) * kPanelWidth / bins;
    const double bar = static_cast<double>(counts[b]) / samples / fraction_top * kPanelHeight;
    canvas.fill(x0, panel.bottom() - bar, std::max(x0 + 1, x1 - 1), panel.bottom(), kInk);
  }
  auto column = [&](double v) { return panel.x + (v - lo) / (hi - lo) * kPanelWidth; };
  canvas.line(column(a.mean), panel.y, column(a.mean), panel.bottom() - 1, kFit, 1.5);
  drawLegend(
      canvas, panel,
      {{[&](double x, double y) { canvas.fill(x, y - 4, x + 18, y + 4, kInk); }, "values in a bin"},
       {[&](double x, double y) { canvas.line(x + 9, y - 6, x + 9, y + 6, kFit, 1.5); }, "mean"}});
  canvas.unclip();
}

// The 2D density on a log scale over 6 decades below its largest, zero frequency at the
// centre; for independent rows, the first row drawn as a signal instead.
void drawDensity(Canvas& canvas, Panel panel, const Analysis& a) {
  const std::vector<float>& frame = a.first_frame;
  canvas.fill(panel.x, panel.y, panel.right(), panel.bottom(), kPanel);
  if (a.density_2d.empty()) {
    const double span = std::max(a.max - a.min, 1e-30);
    drawAxes(canvas, panel, "the first row",
             {0, static_cast<double>(a.width - 1), false, "x (pixels)"},
             {a.min, a.min + span, false, "value"}, true);
    canvas.clip(panel.x, panel.y, panel.right(), panel.bottom());
    auto row = [&](double v) { return panel.y + (a.max - v) / span * (kPanelHeight - 1); };
    for (int x = 1; x < a.width; ++x) {
      canvas.line(panel.x + (x - 1.0) / (a.width - 1) * (kPanelWidth - 1), row(frame[x - 1]),
                  panel.x + static_cast<double>(x) / (a.width - 1) * (kPanelWidth - 1),
                  row(frame[x]), kInk);
    }
    canvas.unclip();
    return;
  }
  const int half = a.width / 2 + 1;
  const double top = *std::max_element(a.density_2d.begin(), a.density_2d.end());
  const int side = std::min(kPanelWidth, kPanelHeight);
  // A square of -0.5 .. 0.5 cycles a pixel on both axes, centred in the panel.
  const Panel square{panel.x + (kPanelWidth - side) / 2, panel.y};
  canvas.clip(panel.x, panel.y, panel.right(), panel.bottom());
  for (int py = 0; py < side; ++py) {
    for (int px = 0; px < side; ++px) {
      const double fx = (px + 0.5) / side - 0.5, fy = 0.5 - (py + 0.5) / side;
      int kx = static_cast<int>(std::lround(fx * a.width)),
          ky = static_cast<int>(std::lround(fy * a.height));
      if (kx < 0) {  // the mirror image: X(-k) = conj X(k)
        kx = -kx;
        ky = -ky;
      }
      kx = std::min(kx, half - 1);
      ky = ((ky % a.height) + a.height) % a.height;
      const double d = a.density_2d[static_cast<std::size_t>(ky) * half + kx];
      const double t = top > 0 && d > 0 ? 1.0 + std::log10(d / top) / 6.0 : 0.0;
      const float g = grey(t);
      canvas.put(square.x + px, square.y + py, {g, g, g});
    }
  }
  canvas.unclip();
  canvas.text(panel.x, panel.y - 10, "2D power spectrum: 6 decades, black .. white",
              Canvas::Anchor::kLeft, 12, {0.0f, 0.0f, 0.0f});
  const Axis frequencies{-0.5, 0.5, false, ""};
  for (const auto& [at, label] : axisTicks(frequencies, 4)) {
    const double column = square.x + (at + 0.5) * (side - 1);
    const double row = square.y + (0.5 - at) * (side - 1);
    canvas.line(column, square.y + side, column, square.y + side + 4, kAxis);
    canvas.text(column, square.y + side + 17, label, Canvas::Anchor::kCentre, 11, kLabel);
    canvas.line(square.x - 5, row, square.x - 1, row, kAxis);
    canvas.text(square.x - 8, row + 4, label, Canvas::Anchor::kRight, 11, kLabel);
  }
  canvas.frame(square.x - 1, square.y - 1, square.x + side + 1, square.y + side + 1, kAxis);
  canvas.text(square.x + side / 2.0, panel.bottom() + 36, "fx (cycles per pixel)",
              Canvas::Anchor::kCentre, 12, kLabel);
  canvas.text(square.x - 40, square.y + side / 2.0, "fy", Canvas::Anchor::kCentre, 12, kLabel,
              true);
}

// log S against log f: the fit range shaded, decade lines, the bins as dots, the fit as a line.
void drawSpectrum(Canvas& canvas, Panel panel, const Analysis& a) {
  canvas.fill(panel.x, panel.y, panel.right(), panel.bottom(), kPanel);
  const RadialSpectrum& s = a.spectrum;
  double d0 = std::numeric_limits<double>::infinity(), d1 = -d0;
  for (double d : s.density) {
    if (d > 0) {
      d0 = std::min(d0, std::log10(d));
      d1 = std::max(d1, std::log10(d));
    }
  }
  if (!(d1 > d0)) return;
  d0 = std::floor(d0);
  d1 = std::ceil(d1);
  const double f0 = std::log10(s.frequency.front()), f1 = std::log10(0.5 * std::sqrt(2.0));
  auto column = [&](double f) {
    return panel.x + (std::log10(f) - f0) / (f1 - f0) * (kPanelWidth - 1);
  };
  auto row = [&](double log_density) {
    return panel.y + (d1 - log_density) / (d1 - d0) * (kPanelHeight - 1);
  };
  canvas.fill(column(s.fit_range[0]), panel.y, column(s.fit_range[1]) + 1, panel.bottom(), kBand);
  drawAxes(canvas, panel,
           std::isfinite(s.slope)
               ? fmt::format("radial power spectral density: slope {:.3g}", s.slope)
               : std::string("radial power spectral density"),
           {f0, f1, true, "frequency (cycles per pixel)"}, {d0, d1, true, "power density"}, true);
  canvas.clip(panel.x, panel.y, panel.right(), panel.bottom());
  for (std::size_t b = 0; b < s.frequency.size(); ++b) {
    if (!(s.density[b] > 0)) continue;
    canvas.dot(column(s.frequency[b]), row(std::log10(s.density[b])), 1.6, kInk);
  }
  auto fitted = [&](double f) { return (s.intercept + s.slope * std::log(f)) / std::log(10.0); };
  if (std::isfinite(s.slope)) {
    canvas.line(column(s.fit_range[0]), row(fitted(s.fit_range[0])), column(s.fit_range[1]),
                row(fitted(s.fit_range[1])), kFit, 1.5);
  }
  drawLegend(
      canvas, panel,
      {{[&](double x, double y) { canvas.dot(x + 9, y, 2, kInk); }, "radial bins"},
       {[&](double x, double y) { canvas.line(x, y, x + 18, y, kFit, 1.5); }, "least-squares fit"},
       {[&](double x, double y) { canvas.fill(x, y - 5, x + 18, y + 5, kBand); },
        "frequencies fitted"}});
  canvas.unclip();
}

// Top left the first frame, top right the histogram (the mean in red), bottom left the 2D power
// spectrum, bottom right the radial spectrum with its fit.
void writeFigure(const std::string& path, const Analysis& a) {
  constexpr int kCellWidth = kLeft + kPanelWidth + kRight,
                kCellHeight = kTop + kPanelHeight + kBottom;
  Canvas canvas(2 * kCellWidth, 2 * kCellHeight);
  const Panel top_left{kLeft, kTop}, top_right{kCellWidth + kLeft, kTop};
  const Panel bottom_left{kLeft, kCellHeight + kTop};
  const Panel bottom_right{kCellWidth + kLeft, kCellHeight + kTop};
  drawFrame(canvas, top_left, a);
  drawHistogram(canvas, top_right, a);
  drawDensity(canvas, bottom_left, a);
  drawSpectrum(canvas, bottom_right, a);
  writePng(path, canvas.image(), {.srgb = false});
}

int analyze(AnalyzeOptions& o, const GlobalOptions& global) {
  // Every argument checked before any device work.
  std::optional<std::array<double, 2>> fit;
  if (!o.fit.empty()) {
    if (!(o.fit[0] > 0 && o.fit[0] < o.fit[1] && o.fit[1] <= 0.5)) {
      throw JobError("", "--fit",
                     fmt::format("must be LO,HI with 0 < LO < HI <= 0.5 (cycles per "
                                 "pixel), got {},{}",
                                 o.fit[0], o.fit[1]));
    }
    fit = std::array<double, 2>{o.fit[0], o.fit[1]};
  }
  if (o.figure != "none") {
    const std::filesystem::path folder = std::filesystem::absolute(o.figure).parent_path();
    if (!std::filesystem::is_directory(folder)) {
      throw JobError("", "--figure", fmt::format("the folder {} does not exist", folder.string()));
    }
  }
  const Subject subject = subjectOf(o);
  if (subject.width < 2) {
    throw JobError("", subject.job ? "output.width" : subject.files.front(),
                   fmt::format("is {} pixels wide: analyze needs frames at least 2 "
                               "pixels wide",
                               subject.width));
  }
  const auto frame_count =
      static_cast<std::int64_t>(subject.job ? subject.frames.size() : subject.files.size());
  if (frame_count * subject.width * subject.height > kMaxAnalysedValues) {
    throw JobError("", subject.job ? "--frames" : "input",
                   fmt::format("{} frames of {}x{} are more values than one analysis "
                               "keeps ({}): give fewer frames or smaller ones",
                               frame_count, subject.width, subject.height, kMaxAnalysedValues));
  }
  if (fit &&
      spectrumBinsWithin(subject.width, subject.height, subject.rows_independent, *fit) < 2) {
    throw JobError("", "--fit",
                   fmt::format("{},{} holds fewer than 2 of a {}x{} frame's frequency bins: "
                               "widen it",
                               fit->at(0), fit->at(1), subject.width, subject.height));
  }

  if (subject.job) {
    // A frame's values, its colours and the analyzer's spectra: no less than a render's frames
    // in flight on one device, refused before any if the host has not the memory for them.
    SequenceOptions sequence;
    sequence.render.values = true;
    checkHostMemory(*subject.job, sequence, 1, o.max_memory_mib);
  }
  const std::vector<Device> devices = global.openChosenDevices();
  AnalysisOptions analysis_options;
  analysis_options.histogram_bins = o.bins;
  analysis_options.fit = fit;
  analysis_options.rows_independent = subject.rows_independent;
  FieldAnalyzer analyzer(devices.front(), subject.width, subject.height, analysis_options);
  if (subject.job) {
    RenderOptions render_options;
    render_options.values = true;
    FrameRenderer renderer(devices.front(), *subject.job, render_options);
    for (std::int64_t frame : subject.frames) {
      global.trace(fmt::format("rendering frame {}", frame));
      const FrameBuffer image = renderer.render(frame);
      const std::span<const float> values(image.values.data(), image.values.size());
      analyzer.add(values, image.pitch);
    }
  } else {
    for (std::size_t i = 0; i < subject.files.size(); ++i) {
      const std::string& file = subject.files[i];
      FrameBuffer read;
      const FrameBuffer& image =
          i == 0 ? subject.first_file : (read = readExr(file, o.job.limits.max_pixels));
      if (image.width != subject.width || image.height != subject.height) {
        throw JobError("", file,
                       fmt::format("is {}x{}, the first frame {}x{}: a sequence's "
                                   "frames must have one size",
                                   image.width, image.height, subject.width, subject.height));
      }
      const std::vector<float> values = channelOf(image, o.channel);
      analyzer.add(values, subject.width);
    }
  }
  const Analysis analysis = analyzer.finish();
  if (o.format == "json") {
    fmt::print("{}\n", toJson(subject, analysis).dump(2));
  } else if (o.format == "markdown") {
    printMarkdown(subject, analysis);
  } else {
    printTable(subject, analysis);
  }
  if (o.figure != "none") {
    writeFigure(o.figure, analysis);
    if (o.format == "table" && !global.quiet) fmt::print("  {:<14}{}\n", "figure", o.figure);
  }
  return 0;
}

}  // namespace

Command addAnalyzeCommand(CLI::App& parent, const GlobalOptions& global) {
  auto options = std::make_shared<AnalyzeOptions>();
  CLI::App* app = parent.add_subcommand(
      "analyze",
      "Measure a pattern or EXR frames: statistics, spectrum, anisotropy, seams; draw them");
  app->add_option("input", options->inputs,
                  "a job file (TOML), or EXR frames taken as a sequence in order; default: the "
                  "built-in default job")
      ->type_name("JOB.toml|FRAME.exr...");
  app->add_option("--noise", options->noise,
                  "analyse this pattern type: --set pattern.type=NAME over frames 1-2 of seed 1 "
                  "drifting by velocity [0.25, 0, 0.5] a second (--set overrides them)")
      ->type_name("NAME");
  addSetOption(*app, options->job.overrides);
  app->add_option("--frames", options->job.frames,
                  "the job's frames to analyse together (default: its first two, or the one)")
      ->type_name("SPEC");
  app->add_option("--max-pixels", options->job.limits.max_pixels,
                  "the most pixels a frame may have")
      ->type_name("N")
      ->check(CLI::Range(std::int64_t{1}, kLargestMaxPixels).description(""));
  app->add_option("--channel", options->channel,
                  "of EXR frames: y (luminance, Rec. 709), r, g, b or a; a job's pattern values "
                  "are analysed directly")
      ->check(CLI::IsMember({"y", "r", "g", "b", "a"}));
  app->add_option("--bins", options->bins, "histogram bins, 1 to 4096 (default 64)")
      ->type_name("N")
      ->check(CLI::Range(1, 4096).description(""));
  app->add_option("--max-memory", options->max_memory_mib,
                  "host memory a job's frames may take (default: what is available); a job that "
                  "needs more is refused before rendering")
      ->type_name("MIB")
      ->check(CLI::PositiveNumber);
  app->add_option("--fit", options->fit,
                  "the frequencies (cycles per pixel, 0 < LO < HI <= 0.5) to fit the spectrum's "
                  "slope over; default: from the spectrum's peak to 0.25")
      ->type_name("LO,HI")
      ->delimiter(',')
      ->expected(2);
  app->add_flag_callback(
      "--json", [options] { options->format = "json"; }, "print JSON instead of a table");
  app->add_flag_callback(
      "--markdown", [options] { options->format = "markdown"; },
      "print the figures as a Markdown table (docs/noise.md)");
  app->add_option("-o,--figure", options->figure,
                  "the PNG figure to write (frame, histogram, 2D and radial spectrum), or none")
      ->type_name("PATH");
  app->footer(
      "\nThe spectrum is the power spectral density of the mean-free values, each frame Hann-\n"
      "windowed, radially averaged; its slope is that of log density against log frequency\n"
      "(-alpha for 1/f^alpha noise). Seams are shown for patterns with a period and for\n"
      "whole-image noises (and for EXR files): about 1 where a frame tiles.\n"
      "\nExamples:\n"
      "  noisefarm analyze --noise perlin --set output.width=512 --set output.height=512\n"
      "  noisefarm analyze examples/marble-light.toml -o marble-analysis.png\n"
      "  noisefarm analyze --noise colored --set pattern.alpha=2 --json | jq .spectrum.slope\n"
      "  noisefarm analyze out/fire/fire.*.exr --channel r --figure none");
  return {app, [options, &global] { return analyze(*options, global); }};
}

}  // namespace noisefarm::cli
