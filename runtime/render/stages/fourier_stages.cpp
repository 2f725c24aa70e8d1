// SPDX-License-Identifier: Apache-2.0
// The stages of the noises made in the frequency domain: coloured noise (white noise, forward
// FFT, filter, inverse FFT) and spectral synthesis (a random spectrum, inverse FFT), both
// through RealFft, both scaled to unit variance.
#include <cmath>

#include "cl/real_fft.h"
#include "render/stages/whole_image_stage.h"

namespace noisefarm::detail {
namespace {

// The sum over every bin of the full width x rows spectrum (a row in 1D) but the mean of
// |f|^-exponent, f in cycles per pixel: the variance a unit-gain spectrum adds up to.
double powerSum(int width, int rows, bool two_dimensional, double exponent) {
  const int ky_count = two_dimensional ? rows : 1;
  double sum = 0;
  for (int ky = 0; ky < ky_count; ++ky) {
    const double fy = two_dimensional ? std::min(ky, rows - ky) / double(rows) : 0.0;
    for (int kx = 0; kx < width; ++kx) {
      const double fx = std::min(kx, width - kx) / double(width);
      const double f2 = fx * fx + fy * fy;
      if (f2 > 0) sum += std::pow(f2, -0.5 * exponent);
    }
  }
  return sum;
}

class ColoredStage final : public WholeImageStage {
 public:
  explicit ColoredStage(const WholeImageContext& c)
      : device_(c.device),
        width_(c.width),
        rows_(c.height),
        seed_(c.spec.seed),
        two_dimensional_(c.spec.dimensions == 2),
        fft_(c.device, c.width, c.height, c.spec.dimensions == 2) {
    // Gain c with output variance c^2 N sum |H|^2 = 1 for white noise of variance 1 (N samples
    // a transform); white noise (alpha 0) passes unchanged, its mean included.
    const auto alpha = static_cast<cl_float>(std::get<double>(c.spec.params.at("alpha")));
    const double samples = two_dimensional_ ? double(width_) * rows_ : width_;
    const double filter_power =
        alpha == 0.0f ? samples : powerSum(width_, rows_, two_dimensional_, alpha);
    const auto gain = static_cast<cl_float>(1.0 / std::sqrt(samples * filter_power));
    device_.checkAllocation(fft_.spectrumBytes(), "coloured noise's spectrum", width_, rows_);
    spectrum_ =
        device_.buffer(CL_MEM_READ_WRITE, fft_.spectrumBytes(), "coloured noise's spectrum");
    gains_ = device_.buffer(CL_MEM_READ_WRITE, bins() * sizeof(cl_float), "coloured noise's gains");
    cl::Kernel gains(c.program, "colored_gains");
    setArgs(gains, gains_, width_, rows_, two_dimensional_, alpha, gain);
    device_.queue.enqueueNDRangeKernel(gains, cl::NullRange, cl::NDRange(width_ / 2 + 1, rows_));
    white_ = cl::Kernel(c.program, "colored_white");
    filter_ = cl::Kernel(c.program, "colored_filter");
  }

  void enqueue(const cl::Buffer& values, std::int64_t frame, double, int, int) override {
    setArgs(white_, values, width_, static_cast<cl_int>(frame), seed_);
    device_.queue.enqueueNDRangeKernel(white_, cl::NullRange, cl::NDRange(width_, rows_));
    fft_.forward(values, spectrum_);
    setArgs(filter_, spectrum_, gains_);
    device_.queue.enqueueNDRangeKernel(filter_, cl::NullRange, cl::NDRange(bins()));
    fft_.inverse(spectrum_, values);
  }

 private:
  std::size_t bins() const { return (static_cast<std::size_t>(width_) / 2 + 1) * rows_; }

  Device::Impl& device_;
  cl_int width_, rows_;
  cl_uint seed_;
  cl_int two_dimensional_;
  RealFft fft_;
  cl::Buffer spectrum_;
  cl::Buffer gains_;  // the filter, bin by bin
  cl::Kernel white_, filter_;
};

class SpectralStage final : public WholeImageStage {
 public:
  explicit SpectralStage(const WholeImageContext& c)
      : device_(c.device),
        fft_(c.device, c.width, c.height, c.spec.dimensions == 2, /*inverse_only=*/true) {
    const Params& params = c.spec.params;
    const auto beta = static_cast<cl_float>(std::get<double>(params.at("beta")));
    // A Hermitian pair of bins adds |X(k)|^2 + |X(-k)|^2 to the variance, so unit variance
    // takes gain^2 sum |f|^-beta = 1 (the amplitudes' gaussians have variance 1).
    const bool two_dimensional = c.spec.dimensions == 2;
    const auto gain =
        static_cast<cl_float>(1.0 / std::sqrt(powerSum(c.width, c.height, two_dimensional, beta)));
    bin_count_ = (static_cast<std::size_t>(c.width) / 2 + 1) * c.height;
    device_.checkAllocation(bin_count_ * sizeof(cl_float4), "spectral synthesis's spectrum",
                            c.width, c.height);
    spectrum_ =
        device_.buffer(CL_MEM_READ_WRITE, fft_.spectrumBytes(), "spectral synthesis's spectrum");
    bins_ = device_.buffer(CL_MEM_READ_WRITE, bin_count_ * sizeof(cl_float4),
                           "spectral synthesis's bins");
    cl::Kernel prepare(c.program, "spectral_bins");
    setArgs(prepare, bins_, c.width, c.height, static_cast<cl_int>(two_dimensional), beta, gain,
            static_cast<cl_float>(std::get<double>(params.at("evolution"))),
            static_cast<cl_float>(std::get<double>(params.at("dispersion"))),
            static_cast<cl_uint>(c.spec.seed));
    device_.queue.enqueueNDRangeKernel(prepare, cl::NullRange,
                                       cl::NDRange(c.width / 2 + 1, c.height));
    spectrum_kernel_ = cl::Kernel(c.program, "spectral_spectrum");
  }

  void enqueue(const cl::Buffer& values, std::int64_t, double time, int, int) override {
    setArgs(spectrum_kernel_, bins_, spectrum_, static_cast<cl_float>(time));
    device_.queue.enqueueNDRangeKernel(spectrum_kernel_, cl::NullRange, cl::NDRange(bin_count_));
    fft_.inverse(spectrum_, values);
  }

 private:
  Device::Impl& device_;
  RealFft fft_;
  std::size_t bin_count_ = 0;
  cl::Buffer spectrum_;
  cl::Buffer bins_;  // what does not change between frames, bin by bin
  cl::Kernel spectrum_kernel_;
};

}  // namespace

std::unique_ptr<WholeImageStage> makeColoredStage(const WholeImageContext& context) {
  return std::make_unique<ColoredStage>(context);
}

std::unique_ptr<WholeImageStage> makeSpectralStage(const WholeImageContext& context) {
  return std::make_unique<SpectralStage>(context);
}

}  // namespace noisefarm::detail
