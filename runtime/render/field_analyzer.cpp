// SPDX-License-Identifier: Apache-2.0
// FieldAnalyzer: statistics on the host in double precision, the frames' Fourier transforms on
// the device through RealFft.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <numeric>
#include <stdexcept>

#include <fmt/format.h>

#include "cl/device_impl.h"
#include "cl/real_fft.h"
#include "noisefarm/analysis.h"
#include "noisefarm/error.h"

namespace noisefarm {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The symmetric Hann window sin^2(pi (n + 1/2) / size): smooth, never quite zero at the edges.
std::vector<double> hannWindow(int size) {
  std::vector<double> window(size);
  for (int n = 0; n < size; ++n) {
    const double s = std::sin(std::numbers::pi * (n + 0.5) / size);
    window[n] = s * s;
  }
  return window;
}

// The least-squares line through (log f, log S) over the bins in `range` with S > 0: {slope,
// intercept}, NaN for fewer than two.
std::array<double, 2> logLogFit(const RadialSpectrum& spectrum, std::array<double, 2> range) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  int count = 0;
  for (std::size_t b = 0; b < spectrum.frequency.size(); ++b) {
    const double f = spectrum.frequency[b];
    if (f < range[0] || f > range[1] || !(spectrum.density[b] > 0)) continue;
    const double x = std::log(f), y = std::log(spectrum.density[b]);
    sx += x;
    sy += y;
    sxx += x * x;
    sxy += x * y;
    ++count;
  }
  const double denominator = count * sxx - sx * sx;
  if (count < 2 || !(denominator > 0)) return {kNaN, kNaN};
  const double slope = (count * sxy - sx * sy) / denominator;
  return {slope, (sy - slope * sx) / count};
}

// The radial bins are 1 / side apart, side / 2 of them up to Nyquist's 0.5.
int radialSide(int width, int height, bool rows_independent) {
  return rows_independent ? width : std::min(width, height);
}

int binsWithin(const RadialSpectrum& spectrum, std::array<double, 2> range) {
  int count = 0;
  for (std::size_t b = 0; b < spectrum.frequency.size(); ++b) {
    const double f = spectrum.frequency[b];
    count += f >= range[0] && f <= range[1] && spectrum.density[b] > 0;
  }
  return count;
}

}  // namespace

int spectrumBinsWithin(int width, int height, bool rows_independent, std::array<double, 2> range) {
  const int side = radialSide(width, height, rows_independent);
  const int bins = side / 2;  // the last bin, k = side / 2, at Nyquist's frequency or below it
  const int last = std::min(static_cast<int>(std::floor(range[1] * side)), bins);
  return std::max(0, last - static_cast<int>(std::ceil(range[0] * side)) + 1);
}

struct FieldAnalyzer::Impl {
  Device device;
  int width, height;
  AnalysisOptions options;
  detail::RealFft fft;
  cl::Buffer real_buffer, spectrum_buffer;
  std::vector<double> window_x, window_y;
  double window_energy = 0;  // sum of the window's squares over one transform
  std::vector<std::vector<float>> frames;
  std::vector<double> density_sum;  // of the half spectrum's bins, over frames (and rows)

  Impl(const Device& d, int w, int h, const AnalysisOptions& o)
      : device(d),
        width(w),
        height(h),
        options(o),
        fft(d.impl(), w, h, !o.rows_independent),
        window_x(hannWindow(w)),
        window_y(o.rows_independent ? std::vector<double>(h, 1.0) : hannWindow(h)) {
    real_buffer = device.impl().buffer(CL_MEM_READ_WRITE, fft.realBytes(), "the analysed frame");
    spectrum_buffer = device.impl().buffer(CL_MEM_READ_WRITE, fft.spectrumBytes(), "its spectrum");
    // In 1D a transform is one row.
    for (double wx : window_x) {
      for (int y = 0; y < (o.rows_independent ? 1 : h); ++y) {
        window_energy += wx * wx * window_y[y] * window_y[y];
      }
    }
    density_sum.assign(static_cast<std::size_t>(w / 2 + 1) * h, 0.0);
  }

  std::size_t pixels() const { return static_cast<std::size_t>(width) * height; }

  // Adds the frame's |X|^2 to density_sum: its finite values less their mean, windowed (the
  // others as the mean).
  void transform(const std::vector<float>& frame) {
    double sum = 0;
    std::size_t finite = 0;
    for (float v : frame) {
      if (std::isfinite(v)) {
        sum += v;
        ++finite;
      }
    }
    const double mean = finite ? sum / static_cast<double>(finite) : 0.0;
    std::vector<float> windowed(pixels());
    for (int y = 0; y < height; ++y) {
      for (int x = 0; x < width; ++x) {
        const std::size_t i = static_cast<std::size_t>(y) * width + x;
        const double v = std::isfinite(frame[i]) ? frame[i] - mean : 0.0;
        windowed[i] = static_cast<float>(v * window_x[x] * window_y[y]);
      }
    }
    cl::CommandQueue& queue = device.impl().queue;
    queue.enqueueWriteBuffer(real_buffer, CL_TRUE, 0, fft.realBytes(), windowed.data());
    fft.forward(real_buffer, spectrum_buffer);
    std::vector<float> coefficients(density_sum.size() * 2);
    queue.enqueueReadBuffer(spectrum_buffer, CL_TRUE, 0, fft.spectrumBytes(), coefficients.data());
    for (std::size_t i = 0; i < density_sum.size(); ++i) {
      const double re = coefficients[2 * i], im = coefficients[2 * i + 1];
      density_sum[i] += re * re + im * im;
    }
  }

  // The density of each half-spectrum bin (in 1D, of each row's own spectrum), averaged over
  // the frames: |X|^2 / (N sum w^2) sums to the variance over the N coefficients of a
  // transform (Parseval), and a coefficient spans 1 / N (cycles/pixel)^2 (cycles/pixel in 1D).
  std::vector<double> density() const {
    std::vector<double> d(density_sum);
    for (double& s : d) s /= static_cast<double>(frames.size()) * window_energy;
    return d;
  }

  // Calls visit(density, f, angle, weight) for every coefficient of the half spectrum in `d`
  // but the mean: f its radial frequency in cycles per pixel, angle its direction folded into
  // [0, 45] degrees (0 on an axis, 45 on a diagonal), weight how many coefficients of the full
  // spectrum it stands for (its mirror image too, but for the columns that are their own mirror:
  // kx = 0, and kx = width / 2 for an even width). Independent rows: each row's spectrum along x.
  template <class Visit>
  void forEachCoefficient(const std::vector<double>& d, Visit&& visit) const {
    const int half = width / 2 + 1;
    for (int ky = 0; ky < height; ++ky) {
      const double fy = options.rows_independent ? 0.0
                        : ky <= height / 2       ? static_cast<double>(ky) / height
                                                 : static_cast<double>(ky - height) / height;
      for (int kx = 0; kx < half; ++kx) {
        const double fx = static_cast<double>(kx) / width, f = std::hypot(fx, fy);
        if (f == 0) continue;
        double angle = std::atan2(std::fabs(fy), fx) * 180.0 / std::numbers::pi;
        if (angle > 45.0) angle = 90.0 - angle;
        const double weight = kx == 0 || 2 * kx == width ? 1.0 : 2.0;
        visit(d[static_cast<std::size_t>(ky) * half + kx], f, angle, weight);
      }
    }
  }

  int side() const { return radialSide(width, height, options.rows_independent); }

  // The radial bin of frequency f: 1 .. side() / 2, or 0 for none (the mean, and beyond
  // Nyquist's radius).
  std::size_t ringOf(double f) const {
    const auto ring = static_cast<std::size_t>(std::lround(f / (1.0 / side())));
    return ring <= static_cast<std::size_t>(side() / 2) ? ring : 0;
  }

  RadialSpectrum radialSpectrum(const std::vector<double>& d) const {
    const double step = 1.0 / side();
    const auto bins = static_cast<std::size_t>(side() / 2);
    RadialSpectrum spectrum;
    spectrum.density.assign(bins, 0.0);
    std::vector<double> weights(bins, 0.0);
    forEachCoefficient(d, [&](double density, double f, double, double weight) {
      if (const std::size_t ring = ringOf(f); ring > 0) {
        spectrum.density[ring - 1] += weight * density;
        weights[ring - 1] += weight;
      }
    });
    for (std::size_t b = 0; b < bins; ++b) {
      spectrum.frequency.push_back(static_cast<double>(b + 1) * step);
      if (weights[b] > 0) spectrum.density[b] /= weights[b];
    }
    const auto peak = std::max_element(spectrum.density.begin(), spectrum.density.end());
    spectrum.peak_frequency = spectrum.frequency[peak - spectrum.density.begin()];
    if (options.fit) {
      spectrum.fit_range = *options.fit;
    } else {
      spectrum.fit_range = {spectrum.peak_frequency, 0.25};
      if (binsWithin(spectrum, spectrum.fit_range) < 4) spectrum.fit_range = {step, 0.5};
    }
    const auto [slope, intercept] = logLogFit(spectrum, spectrum.fit_range);
    spectrum.slope = slope;
    spectrum.intercept = intercept;
    return spectrum;
  }

  // Over the rings whose mean density is within kAnisotropyDecades of the peak's (where the
  // power is that shows), each coefficient's density over its ring's mean, so that every ring
  // counts alike: weighted by power, the handful of coefficients of the lowest rings would
  // decide alone, and one frame's ratio would scatter by tens of percent.
  double anisotropy(const std::vector<double>& d, const RadialSpectrum& radial) const {
    constexpr double kAnisotropyDecades = 2;
    const double peak = *std::max_element(radial.density.begin(), radial.density.end());
    const double floor = peak * std::pow(10.0, -kAnisotropyDecades);
    double axis = 0, diagonal = 0, axis_weight = 0, diagonal_weight = 0;
    forEachCoefficient(d, [&](double density, double f, double angle, double weight) {
      const std::size_t ring = ringOf(f);
      if (ring == 0) return;
      const double ring_density = radial.density[ring - 1];
      if (!(ring_density > 0) || ring_density < floor) return;
      if (angle < 15.0) {
        axis += weight * density / ring_density;
        axis_weight += weight;
      } else if (angle > 30.0) {
        diagonal += weight * density / ring_density;
        diagonal_weight += weight;
      }
    });
    if (axis_weight == 0 || diagonal_weight == 0 || !(diagonal > 0)) return kNaN;
    return (axis / axis_weight) / (diagonal / diagonal_weight);
  }

  // RMS of the differences across the wrap over that of neighbours, along x (`along_x`) or y.
  double seam(bool along_x) const {
    double wrap = 0, inside = 0;
    std::int64_t wrap_count = 0, inside_count = 0;
    const int length = along_x ? width : height, lines = along_x ? height : width;
    auto at = [&](const std::vector<float>& frame, int line, int i) {
      return static_cast<double>(along_x ? frame[static_cast<std::size_t>(line) * width + i]
                                         : frame[static_cast<std::size_t>(i) * width + line]);
    };
    for (const std::vector<float>& frame : frames) {
      for (int line = 0; line < lines; ++line) {
        for (int i = 0; i < length; ++i) {
          const double difference = at(frame, line, (i + 1) % length) - at(frame, line, i);
          if (!std::isfinite(difference)) continue;
          if (i + 1 == length) {
            wrap += difference * difference;
            ++wrap_count;
          } else {
            inside += difference * difference;
            ++inside_count;
          }
        }
      }
    }
    if (wrap_count == 0 || inside_count == 0) return kNaN;
    if (inside == 0) return wrap == 0 ? 1.0 : std::numeric_limits<double>::infinity();
    return std::sqrt((wrap / static_cast<double>(wrap_count)) /
                     (inside / static_cast<double>(inside_count)));
  }

  static double correlation(const std::vector<float>& a, const std::vector<float>& b) {
    double sa = 0, sb = 0, saa = 0, sbb = 0, sab = 0;
    std::int64_t n = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
      if (!std::isfinite(a[i]) || !std::isfinite(b[i])) continue;
      sa += a[i];
      sb += b[i];
      ++n;
    }
    if (n == 0) return kNaN;
    const double ma = sa / static_cast<double>(n), mb = sb / static_cast<double>(n);
    for (std::size_t i = 0; i < a.size(); ++i) {
      if (!std::isfinite(a[i]) || !std::isfinite(b[i])) continue;
      const double da = a[i] - ma, db = b[i] - mb;
      saa += da * da;
      sbb += db * db;
      sab += da * db;
    }
    return saa > 0 && sbb > 0 ? sab / std::sqrt(saa * sbb) : kNaN;
  }
};

FieldAnalyzer::FieldAnalyzer(const Device& device, int width, int height, AnalysisOptions options) {
  if (width < 2 || height < 1) {
    throw Error(fmt::format("cannot analyse a {}x{} frame: it needs at least 2 pixels across",
                            width, height),
                ExitCode::kBadInput);
  }
  if (options.histogram_bins < 1) {
    throw Error("an analysis needs at least 1 histogram bin", ExitCode::kBadInput);
  }
  impl_ = std::make_unique<Impl>(device, width, height, options);
}

FieldAnalyzer::~FieldAnalyzer() = default;

void FieldAnalyzer::add(Span<const float> values, int pitch) {
  Impl& impl = *impl_;
  if (pitch < impl.width ||
      values.size() < static_cast<std::size_t>(impl.height - 1) * pitch + impl.width) {
    throw std::invalid_argument("FieldAnalyzer::add: fewer values than the frame's size");
  }
  std::vector<float> frame(impl.pixels());
  for (int y = 0; y < impl.height; ++y) {
    const auto row = values.subspan(static_cast<std::size_t>(y) * pitch, impl.width);
    std::copy(row.begin(), row.end(), frame.begin() + static_cast<std::ptrdiff_t>(y) * impl.width);
  }
  impl.transform(frame);
  impl.frames.push_back(std::move(frame));
}

Analysis FieldAnalyzer::finish() {
  const Impl& impl = *impl_;
  Analysis a;
  a.width = impl.width;
  a.height = impl.height;
  a.frames = static_cast<std::int64_t>(impl.frames.size());
  a.min = std::numeric_limits<double>::infinity();
  a.max = -a.min;
  double sum = 0;
  for (const std::vector<float>& frame : impl.frames) {
    for (float v : frame) {
      if (!std::isfinite(v)) {
        ++a.non_finite;
        continue;
      }
      ++a.samples;
      sum += v;
      a.min = std::min<double>(a.min, v);
      a.max = std::max<double>(a.max, v);
    }
  }
  if (a.samples == 0) {
    throw Error(a.frames == 0 ? "nothing to analyse: no frame was given"
                              : "nothing to analyse: no value of the frames is finite",
                ExitCode::kBadInput);
  }
  a.mean = sum / static_cast<double>(a.samples);
  const int bins = impl.options.histogram_bins;
  a.histogram = {a.min, a.max, std::vector<std::int64_t>(bins, 0)};
  const double bin_width = (a.max - a.min) / bins;
  double squares = 0;
  for (const std::vector<float>& frame : impl.frames) {
    for (float v : frame) {
      if (!std::isfinite(v)) continue;
      squares += (v - a.mean) * (v - a.mean);
      const int bin = bin_width > 0 ? static_cast<int>((v - a.min) / bin_width) : 0;
      ++a.histogram.counts[std::clamp(bin, 0, bins - 1)];
    }
  }
  a.variance = squares / static_cast<double>(a.samples);

  const std::vector<double> density = impl.density();
  a.spectrum = impl.radialSpectrum(density);
  if (!impl.options.rows_independent) {
    a.density_2d = density;
    if (const double ratio = impl.anisotropy(density, a.spectrum); std::isfinite(ratio)) {
      a.anisotropy = ratio;
    }
  }
  if (impl.width >= 3) a.seam_x = impl.seam(true);
  if (!impl.options.rows_independent && impl.height >= 3) a.seam_y = impl.seam(false);
  for (std::size_t f = 1; f < impl.frames.size(); ++f) {
    a.temporal_correlation.push_back(Impl::correlation(impl.frames[f - 1], impl.frames[f]));
  }
  a.first_frame = impl.frames.front();
  return a;
}

}  // namespace noisefarm
