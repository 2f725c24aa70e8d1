// SPDX-License-Identifier: Apache-2.0
// Real <-> half-complex discrete Fourier transforms on a device, through VkFFT's OpenCL backend.
// vkFFT.h is included by real_fft.cpp only: it is large and slow to compile.
#pragma once

#include <cstddef>
#include <memory>

#include "cl/cl.h"
#include "cl/device_impl.h"

namespace noisefarm::detail {

// Transforms of a width x rows array of floats (row-major, tightly packed): one 2D transform when
// `two_dimensional`, else `rows` independent 1D transforms of length `width`. Most sizes work,
// odd and prime ones too (VkFFT falls back on Bluestein's algorithm for prime factors above 13),
// except: width 1 (VkFFT error 3001), very large odd widths such as 78125 (error 3003), and
// widths above 16384 with a prime factor above 13, which VkFFT plans and then crashes on at the
// first launch (refused here, before VkFFT sees them).
//
// The plan holds the device's context and queue (retained) and the kernels VkFFT compiled; it
// is not thread-safe: one caller at a time per RealFft.
class RealFft {
 public:
  // Plans both directions, or only the inverse when `inverse_only` (about 40% less plan time;
  // forward() then throws). Runs one transform in each planned direction and waits for it, so
  // that the device compiler's first-launch work is done here. Throws Error (kRenderFailure)
  // naming the size and the VkFFT error number when VkFFT refuses the plan, ClError for a
  // failed OpenCL call, Error (kBadInput) for a size below 1 or a width refused above.
  RealFft(Device::Impl& device, int width, int rows, bool two_dimensional,
          bool inverse_only = false);
  ~RealFft();
  RealFft(const RealFft&) = delete;
  RealFft& operator=(const RealFft&) = delete;

  int width() const noexcept { return width_; }
  int rows() const noexcept { return rows_; }

  // The half spectrum: (width / 2 + 1) x rows complex values (float2: re, im), row-major.
  // Element (kx, ky) is the coefficient of frequency (kx / width, ky / rows) in standard DFT
  // order: ky >= rows / 2 (rounded up) holds the negative frequencies ky - rows. In 1D mode each
  // row is its own spectrum and ky is just the row.
  std::size_t spectrumBytes() const noexcept;
  // width x rows floats.
  std::size_t realBytes() const noexcept;

  // Unnormalised forward DFT, X[k] = sum_n x[n] exp(-2 pi i k.n / N), from `real` (realBytes())
  // into `spectrum` (spectrumBytes()). `real` is left as it was. Enqueued on the device's queue;
  // does not block.
  void forward(const cl::Buffer& real, const cl::Buffer& spectrum);

  // Unnormalised inverse, x[n] = sum_k X[k] exp(+2 pi i k.n / N), the full spectrum taken as
  // the Hermitian extension of the half spectrum. The half spectrum must itself be consistent
  // with that: in 2D the kx = 0 column (and kx = width / 2 for an even width) must satisfy
  // X[kx, rows - ky] = conj(X[kx, ky]), and the purely real bins must have no imaginary part;
  // VkFFT does not symmetrise them and otherwise returns something that is not the real
  // transform. Overwrites `spectrum`. Enqueued on the device's queue; does not block.
  void inverse(const cl::Buffer& spectrum, const cl::Buffer& real);

 private:
  struct Plan;

  void append(int direction, const cl::Buffer& real, const cl::Buffer& spectrum);

  int width_;
  int rows_;
  std::unique_ptr<Plan> plan_;
};

}  // namespace noisefarm::detail
