// SPDX-License-Identifier: Apache-2.0
// `noisefarm plot`: draws 1D signals (the "x,value" CSV that `render --csv` writes for one-row
// frames) as lines into a PNG, one colour each, over ticked axes with a legend of their files,
// for looking at 1D noise and turbulence.
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "commands/canvas.h"
#include "commands/commands.h"
#include "noisefarm/error.h"
#include "noisefarm/output.h"

namespace noisefarm::cli {
namespace {

using Signal = std::vector<std::pair<double, double>>;

// The (x, value) rows of a CSV with an "x,value" header. Throws JobError naming the file.
Signal readSignal(const std::string& path) {
  // 2^16 samples, the widest frame, of two numbers in %.9g are about 1.6 MB.
  std::istringstream in(readTextFile(path, std::size_t{16} << 20));
  std::string line;
  if (!std::getline(in, line) || line.rfind("x,value", 0) != 0) {
    throw JobError("", path, "must start with the header x,value (render --csv of a 1-row frame)");
  }
  Signal signal;
  for (int number = 2; std::getline(in, line); ++number) {
    double x = 0, value = 0;
    char comma = 0;
    std::istringstream fields(line);
    if (!(fields >> x >> comma >> value) || comma != ',' || !std::isfinite(x) ||
        !std::isfinite(value)) {
      throw JobError(fmt::format("{}:{}", path, number), "line",
                     fmt::format("must be x,value, got '{}'", line));
    }
    signal.emplace_back(x, value);
  }
  if (signal.size() < 2) throw JobError("", path, "needs at least two samples");
  return signal;
}

// Linear-light colours of successive signals.
constexpr std::array<Colour, 4> kColours = {
    {{0.02f, 0.12f, 0.5f}, {0.6f, 0.05f, 0.02f}, {0.02f, 0.3f, 0.05f}, {0.4f, 0.2f, 0.0f}}};

// The plot's margins: tick labels left and below, the legend above.
constexpr int kLeft = 64, kRight = 16, kBottom = 40;
constexpr Colour kAxis = {0.3f, 0.3f, 0.3f}, kGrid = {0.85f, 0.85f, 0.85f};
constexpr Colour kLabel = {0.03f, 0.03f, 0.03f};

// The signals as lines over x and value axes with ticks and grid lines, a legend of their
// files above.
void drawSignals(Canvas& canvas, const std::vector<Signal>& signals,
                 const std::vector<std::string>& names) {
  double x0 = signals[0].front().first, x1 = x0, v0 = signals[0].front().second, v1 = v0;
  for (const Signal& signal : signals) {
    for (const auto& [x, v] : signal) {
      x0 = std::min(x0, x);
      x1 = std::max(x1, x);
      v0 = std::min(v0, v);
      v1 = std::max(v1, v);
    }
  }
  if (!(x1 > x0)) x1 = x0 + 1;
  const double margin = 0.05 * std::max(v1 - v0, 1e-9);
  v0 -= margin;
  v1 += margin;
  const int top = 12 + 16 * static_cast<int>(signals.size());
  const int left = kLeft, right = canvas.width() - kRight, bottom = canvas.height() - kBottom;
  auto column = [&](double x) { return left + (x - x0) / (x1 - x0) * (right - left - 1); };
  auto row = [&](double v) { return top + (v1 - v) / (v1 - v0) * (bottom - top - 1); };

  const std::vector<double> x_ticks = ticks(x0, x1, std::max(2, (right - left) / 90));
  const std::vector<double> v_ticks = ticks(v0, v1, std::max(2, (bottom - top) / 50));
  const double x_step = x_ticks.size() > 1 ? x_ticks[1] - x_ticks[0] : 1.0;
  const double v_step = v_ticks.size() > 1 ? v_ticks[1] - v_ticks[0] : 1.0;
  for (const double x : x_ticks) {
    canvas.line(column(x), top, column(x), bottom - 1, kGrid);
    canvas.line(column(x), bottom, column(x), bottom + 4, kAxis);
    canvas.text(column(x), bottom + 17, tickLabel(x, x_step), Canvas::Anchor::kCentre, 11, kLabel);
  }
  for (const double v : v_ticks) {
    canvas.line(left, row(v), right - 1, row(v), v == 0 ? kAxis : kGrid);
    canvas.line(left - 5, row(v), left - 1, row(v), kAxis);
    canvas.text(left - 8, row(v) + 4, tickLabel(v, v_step), Canvas::Anchor::kRight, 11, kLabel);
  }
  canvas.frame(left, top, right, bottom, kAxis);
  canvas.text((left + right) / 2.0, canvas.height() - 6, "x", Canvas::Anchor::kCentre, 12, kLabel);
  canvas.text(16, (top + bottom) / 2.0, "value", Canvas::Anchor::kCentre, 12, kLabel, true);

  canvas.clip(left + 1, top + 1, right - 1, bottom - 1);
  for (std::size_t s = 0; s < signals.size(); ++s) {
    const Colour& colour = kColours[s % kColours.size()];
    for (std::size_t i = 1; i < signals[s].size(); ++i) {
      canvas.line(column(signals[s][i - 1].first), row(signals[s][i - 1].second),
                  column(signals[s][i].first), row(signals[s][i].second), colour, 1.25);
    }
  }
  canvas.unclip();
  for (std::size_t s = 0; s < signals.size(); ++s) {
    const double y = 8 + 16 * static_cast<double>(s) + 8;
    const Colour& colour = kColours[s % kColours.size()];
    canvas.line(left, y - 4, left + 24, y - 4, colour, 2);
    canvas.text(left + 32, y, printable(std::filesystem::path(names[s]).filename().string()),
                Canvas::Anchor::kLeft, 12, {0.0f, 0.0f, 0.0f});
  }
}

}  // namespace

Command addPlotCommand(CLI::App& parent, const GlobalOptions&) {
  struct Options {
    std::vector<std::string> inputs;
    std::string output = "plot.png";
    int width = 1024;
    int height = 512;
  };
  auto options = std::make_shared<Options>();
  CLI::App* app =
      parent.add_subcommand("plot", "Draw 1D signals (render --csv of 1-row frames) into a PNG");
  app->add_option("csv", options->inputs, "x,value files, drawn in order")->required();
  app->add_option("-o,--output", options->output, "the PNG to write");
  app->add_option("--width", options->width, "in pixels")->check(CLI::Range(64, 8192));
  app->add_option("--height", options->height, "in pixels")->check(CLI::Range(64, 8192));
  app->footer(
      "\nExamples:\n"
      "  noisefarm render examples/turbulence-1d.toml --csv\n"
      "  noisefarm render examples/turbulence-1d-strong.toml --csv\n"
      "  noisefarm plot out/turbulence-1d/turbulence-1d.0001.csv \\\n"
      "      out/turbulence-1d-strong/turbulence-1d-strong.0001.csv -o turbulence-1d.png");
  return {app, [options] {
            std::vector<Signal> signals;
            for (const std::string& input : options->inputs) signals.push_back(readSignal(input));
            Canvas canvas(options->width, options->height);
            drawSignals(canvas, signals, options->inputs);
            writePng(options->output, canvas.image(), {.srgb = false});
            return 0;
          }};
}

}  // namespace noisefarm::cli
