// SPDX-License-Identifier: Apache-2.0
// RealFft over VkFFT's OpenCL backend: the one translation unit that includes vkFFT.h.
#include "cl/real_fft.h"

#include <fmt/format.h>

#include <cstdint>
#include <string>
#include <utility>

#include "noisefarm/error.h"

// vkFFT.h is C-style code that is not clean under our warning flags; CMake also adds its
// directory as SYSTEM.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wconversion"
#pragma GCC diagnostic ignored "-Wfloat-conversion"
#pragma GCC diagnostic ignored "-Wsign-compare"
#pragma GCC diagnostic ignored "-Wshadow"
#pragma GCC diagnostic ignored "-Wpedantic"
#pragma GCC diagnostic ignored "-Wunused-parameter"
#pragma GCC diagnostic ignored "-Wunused-variable"
#pragma GCC diagnostic ignored "-Wunused-but-set-variable"
#pragma GCC diagnostic ignored "-Wunused-function"
#if !defined(__clang__)  // clang (and clang-tidy) has no such warning
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <vkFFT.h>
#pragma GCC diagnostic pop

namespace noisefarm::detail {
namespace {

// VkFFTAppend's direction argument.
constexpr int kForward = -1;
constexpr int kInverse = 1;

// VkFFT 1.2.26 on PoCL 3.1 plans, then crashes the process at the first launch (a segfault in
// the generated kernel), for widths above 16384 that need Bluestein's algorithm on the R2C axis:
// a prime factor above 13. The same lengths work as columns, and smaller ones as rows.
constexpr int kMaxBluesteinWidth = 16384;

int largestPrimeFactor(int n) {
  int largest = 1;
  for (int p = 2; p <= n / p; ++p) {
    while (n % p == 0) {
      largest = p;
      n /= p;
    }
  }
  return n > 1 ? n : largest;
}

}  // namespace

// Everything the VkFFT application points to lives here, next to it, and outlives it: VkFFT
// keeps the addresses of the device, context, size and buffer handles given at plan time.
struct RealFft::Plan {
  cl::Device device;
  cl::Context context;
  cl::CommandQueue queue;
  cl_device_id device_handle = nullptr;
  cl_context context_handle = nullptr;
  cl_command_queue queue_handle = nullptr;
  // The buffers of the current call: `buffer` (the spectrum) and `inputBuffer` (the real array)
  // in VkFFT's terms, whichever the direction. VkFFT reads them through these addresses at each
  // launch.
  cl_mem spectrum_handle = nullptr;
  cl_mem real_handle = nullptr;
  std::uint64_t spectrum_bytes = 0;
  std::uint64_t real_bytes = 0;
  bool inverse_only = false;
  std::string what;  // "2D 1920x1080 real transform on 0:0", for messages
  VkFFTApplication app{};
  bool initialised = false;

  ~Plan() {
    if (initialised) deleteVkFFT(&app);
  }
};

RealFft::RealFft(Device::Impl& device, int width, int rows, bool two_dimensional, bool inverse_only)
    : width_(width), rows_(rows), plan_(std::make_unique<Plan>()) {
  Plan& plan = *plan_;
  plan.what = fmt::format("{} {}x{} real transform{} on {}", two_dimensional ? "2D" : "1D", width,
                          rows, two_dimensional ? "" : "s", device.info.id);
  if (width < 1 || rows < 1) {
    throw Error(fmt::format("no FFT plan for the {}: sizes must be at least 1", plan.what),
                ExitCode::kBadInput);
  }
  if (width > kMaxBluesteinWidth && largestPrimeFactor(width) > 13) {
    throw Error(fmt::format("no FFT plan for the {}: VkFFT crashes on widths above {} with a "
                            "prime factor above 13 ({} here)",
                            plan.what, kMaxBluesteinWidth, largestPrimeFactor(width)),
                ExitCode::kBadInput);
  }
  plan.device = device.device;
  plan.context = device.context;
  plan.queue = device.queue;
  plan.device_handle = plan.device();
  plan.context_handle = plan.context();
  plan.queue_handle = plan.queue();
  plan.spectrum_bytes = spectrumBytes();
  plan.real_bytes = realBytes();
  plan.inverse_only = inverse_only;

  // Scratch buffers for the plan and the first launches; the plan does not keep them.
  cl::Buffer real;
  cl::Buffer spectrum;
  cl_util::checked("allocating the buffers to plan the " + plan.what, [&] {
    real = device.buffer(CL_MEM_READ_WRITE, realBytes(), "an FFT's real array");
    spectrum = device.buffer(CL_MEM_READ_WRITE, spectrumBytes(), "an FFT's spectrum");
    plan.queue.enqueueFillBuffer(real, 0.0f, 0, realBytes());
  });
  plan.real_handle = real();
  plan.spectrum_handle = spectrum();

  VkFFTConfiguration config{};
  // A single row is the same transform either way; VkFFT need not plan a length-1 axis.
  config.FFTdim = (two_dimensional && rows > 1) ? 2 : 1;
  config.size[0] = static_cast<std::uint64_t>(width);
  config.size[1] = static_cast<std::uint64_t>(rows);  // the batch of rows in 1D mode
  config.device = &plan.device_handle;
  config.context = &plan.context_handle;
  config.commandQueue = &plan.queue_handle;
  config.performR2C = 1;
  // Out of place: the real array is VkFFT's formatted input, tightly packed (its default row
  // pitch for R2C is width + 2 floats); the spectrum is `buffer`. The inverse reads `buffer` and,
  // with inverseReturnToInputBuffer, writes the real array.
  config.isInputFormatted = 1;
  config.inverseReturnToInputBuffer = 1;
  config.inputBufferStride[0] = static_cast<std::uint64_t>(width);
  config.bufferSize = &plan.spectrum_bytes;
  config.inputBufferSize = &plan.real_bytes;
  config.buffer = &plan.spectrum_handle;
  config.inputBuffer = &plan.real_handle;
  config.makeInversePlanOnly = inverse_only ? 1 : 0;

  const VkFFTResult result = initializeVkFFT(&plan.app, config);
  if (result != VKFFT_SUCCESS) {
    deleteVkFFT(&plan.app);  // initializeVkFFT usually did; deleteVkFFT is idempotent
    throw Error(fmt::format("VkFFT could not plan the {} (VkFFT error {})", plan.what,
                            static_cast<int>(result)),
                ExitCode::kRenderFailure);
  }
  plan.initialised = true;

  // PoCL compiles the kernels again at their first launch: do it now, not in the first frame.
  if (!inverse_only) forward(real, spectrum);
  inverse(spectrum, real);
  cl_util::checked("running the first " + plan.what, [&] { plan.queue.finish(); });
  plan.real_handle = nullptr;
  plan.spectrum_handle = nullptr;
}

RealFft::~RealFft() = default;

std::size_t RealFft::spectrumBytes() const noexcept {
  return (static_cast<std::size_t>(width_) / 2 + 1) * static_cast<std::size_t>(rows_) * 2 *
         sizeof(float);
}

std::size_t RealFft::realBytes() const noexcept {
  return static_cast<std::size_t>(width_) * static_cast<std::size_t>(rows_) * sizeof(float);
}

void RealFft::forward(const cl::Buffer& real, const cl::Buffer& spectrum) {
  if (plan_->inverse_only) {
    throw Error("forward transform asked of the inverse-only plan for the " + plan_->what,
                ExitCode::kRenderFailure);
  }
  append(kForward, real, spectrum);
}

void RealFft::inverse(const cl::Buffer& spectrum, const cl::Buffer& real) {
  append(kInverse, real, spectrum);
}

void RealFft::append(int direction, const cl::Buffer& real, const cl::Buffer& spectrum) {
  Plan& plan = *plan_;
  const char* name = direction == kForward ? "forward" : "inverse";
  // VkFFT does no bounds checks: a short buffer would be overrun on the device.
  const auto [real_size, spectrum_size] =
      cl_util::checked(fmt::format("checking the buffers of the {} {}", name, plan.what), [&] {
        return std::pair{real.getInfo<CL_MEM_SIZE>(), spectrum.getInfo<CL_MEM_SIZE>()};
      });
  if (real_size < realBytes() || spectrum_size < spectrumBytes()) {
    throw Error(
        fmt::format("buffers too small for the {} {}: {} and {} bytes, {} and {} needed", name,
                    plan.what, real_size, spectrum_size, realBytes(), spectrumBytes()),
        ExitCode::kRenderFailure);
  }
  plan.real_handle = real();
  plan.spectrum_handle = spectrum();
  VkFFTLaunchParams launch{};
  launch.commandQueue = &plan.queue_handle;
  launch.buffer = &plan.spectrum_handle;
  launch.inputBuffer = &plan.real_handle;
  const VkFFTResult result = VkFFTAppend(&plan.app, direction, &launch);
  if (result != VKFFT_SUCCESS) {
    throw Error(fmt::format("VkFFT could not run the {} {} (VkFFT error {})", name, plan.what,
                            static_cast<int>(result)),
                ExitCode::kRenderFailure);
  }
}

}  // namespace noisefarm::detail
