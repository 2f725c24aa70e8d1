// The stages of the noises made in the frequency domain: coloured noise (white noise, forward
// FFT, filter, inverse FFT) and spectral synthesis (a random spectrum, inverse FFT), both
// through RealFft, both scaled to unit variance.
#include <cmath>

#include "fft/real_fft.h"
#include "image/image_stage.h"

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

class ColoredStage final : public ImageStage {
 public:
  explicit ColoredStage(const ImageStageContext& c)
      : device_(c.device),
        width_(c.width),
        rows_(c.height),
        seed_(c.spec.seed),
        two_dimensional_(c.spec.dimensions == 2),
        alpha_(static_cast<float>(std::get<double>(c.spec.params.at("alpha")))),
        fft_(c.device, c.width, c.height, c.spec.dimensions == 2) {
    // Gain c with output variance c^2 N sum |H|^2 = 1 for white noise of variance 1 (N samples
    // a transform); white noise (alpha 0) passes unchanged, its mean included.
    const double samples = two_dimensional_ ? double(width_) * rows_ : width_;
    const double filter_power =
        alpha_ == 0.0f ? samples : powerSum(width_, rows_, two_dimensional_, alpha_);
    gain_ = static_cast<cl_float>(1.0 / std::sqrt(samples * filter_power));
    device_.checkAllocation(fft_.spectrumBytes(), "coloured noise's spectrum", width_, rows_);
    spectrum_ = cl::Buffer(device_.context, CL_MEM_READ_WRITE, fft_.spectrumBytes());
    white_ = cl::Kernel(c.program, "colored_white");
    filter_ = cl::Kernel(c.program, "colored_filter");
  }

  void enqueue(const cl::Buffer& values, std::int64_t frame, double, int, int) override {
    setArgs(white_, values, width_, static_cast<cl_int>(frame), seed_);
    device_.queue.enqueueNDRangeKernel(white_, cl::NullRange, cl::NDRange(width_, rows_));
    fft_.forward(values, spectrum_);
    setArgs(filter_, spectrum_, width_, rows_, two_dimensional_, alpha_, gain_);
    device_.queue.enqueueNDRangeKernel(filter_, cl::NullRange, cl::NDRange(width_ / 2 + 1, rows_));
    fft_.inverse(spectrum_, values);
  }

 private:
  Device::Impl& device_;
  cl_int width_, rows_;
  cl_uint seed_;
  cl_int two_dimensional_;
  cl_float alpha_;
  cl_float gain_ = 1;
  RealFft fft_;
  cl::Buffer spectrum_;
  cl::Kernel white_, filter_;
};

class SpectralStage final : public ImageStage {
 public:
  explicit SpectralStage(const ImageStageContext& c)
      : device_(c.device),
        width_(c.width),
        rows_(c.height),
        seed_(c.spec.seed),
        two_dimensional_(c.spec.dimensions == 2),
        beta_(static_cast<float>(std::get<double>(c.spec.params.at("beta")))),
        evolution_(static_cast<float>(std::get<double>(c.spec.params.at("evolution")))),
        dispersion_(static_cast<float>(std::get<double>(c.spec.params.at("dispersion")))),
        fft_(c.device, c.width, c.height, c.spec.dimensions == 2, /*inverse_only=*/true) {
    // A Hermitian pair of bins adds |X(k)|^2 + |X(-k)|^2 to the variance, so unit variance
    // takes gain^2 sum |f|^-beta = 1 (the amplitudes' gaussians have variance 1).
    gain_ =
        static_cast<cl_float>(1.0 / std::sqrt(powerSum(width_, rows_, two_dimensional_, beta_)));
    device_.checkAllocation(fft_.spectrumBytes(), "spectral synthesis's spectrum", width_, rows_);
    spectrum_ = cl::Buffer(device_.context, CL_MEM_READ_WRITE, fft_.spectrumBytes());
    spectrum_kernel_ = cl::Kernel(c.program, "spectral_spectrum");
  }

  void enqueue(const cl::Buffer& values, std::int64_t, double time, int, int) override {
    setArgs(spectrum_kernel_, spectrum_, width_, rows_, two_dimensional_, beta_, gain_, evolution_,
            dispersion_, static_cast<cl_float>(time), seed_);
    device_.queue.enqueueNDRangeKernel(spectrum_kernel_, cl::NullRange,
                                       cl::NDRange(width_ / 2 + 1, rows_));
    fft_.inverse(spectrum_, values);
  }

 private:
  Device::Impl& device_;
  cl_int width_, rows_;
  cl_uint seed_;
  cl_int two_dimensional_;
  cl_float beta_, evolution_, dispersion_;
  cl_float gain_ = 1;
  RealFft fft_;
  cl::Buffer spectrum_;
  cl::Kernel spectrum_kernel_;
};

}  // namespace

std::unique_ptr<ImageStage> makeColoredStage(const ImageStageContext& context) {
  return std::make_unique<ColoredStage>(context);
}

std::unique_ptr<ImageStage> makeSpectralStage(const ImageStageContext& context) {
  return std::make_unique<SpectralStage>(context);
}

}  // namespace noisefarm::detail
