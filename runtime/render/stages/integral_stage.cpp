// SPDX-License-Identifier: Apache-2.0
// Integral noise's stage: white noise, then per order a seeded initial value and prefix scans
// (rows, and columns in 2D), then optionally the de-trend and RMS passes.
#include <cmath>

#include "render/stages/whole_image_stage.h"

namespace noisefarm::detail {
namespace {

class IntegralStage final : public WholeImageStage {
 public:
  explicit IntegralStage(const WholeImageContext& c)
      : device_(c.device),
        width_(c.width),
        height_(c.height),
        seed_(c.spec.seed),
        two_dimensional_(c.spec.dimensions == 2),
        order_(static_cast<int>(std::get<std::int64_t>(c.spec.params.at("order")))),
        detrend_(std::get<bool>(c.spec.params.at("detrend"))),
        white_(c.program, "integral_white"),
        initial_(c.program, "integral_initial"),
        scan_rows_(c.program, "integral_scan_rows"),
        scan_columns_(c.program, "integral_scan_columns"),
        row_sums_(c.program, "integral_row_sums"),
        frame_sums_(c.program, "integral_frame_sums"),
        subtract_fit_(c.program, "integral_subtract_fit"),
        scale_(c.program, "integral_scale") {
    // A power of two (the sums' tree reduction needs one) that every row kernel can run with.
    std::size_t limit = 256;
    for (const cl::Kernel* kernel : {&scan_rows_, &row_sums_}) {
      limit = std::min(limit, kernel->getWorkGroupInfo<CL_KERNEL_WORK_GROUP_SIZE>(device_.device));
    }
    while (row_group_ * 2 <= limit) row_group_ *= 2;
    sums_ = device_.buffer(CL_MEM_READ_WRITE,
                           (static_cast<std::size_t>(height_) + 1) * sizeof(cl_float4),
                           "integral noise's row sums");
  }

  void enqueue(const cl::Buffer& values, std::int64_t frame, double, int, int) override {
    cl::CommandQueue& queue = device_.queue;
    const cl::NDRange pixels(static_cast<std::size_t>(width_), static_cast<std::size_t>(height_));
    const cl::NDRange rows(static_cast<std::size_t>(height_) * row_group_);
    const auto frame_number = static_cast<cl_int>(frame);
    setArgs(white_, values, width_, frame_number, seed_);
    queue.enqueueNDRangeKernel(white_, cl::NullRange, pixels);
    for (int order = order_ - 1; order >= 0; --order) {
      setArgs(initial_, values, width_, frame_number, seed_, order, two_dimensional_);
      queue.enqueueNDRangeKernel(initial_, cl::NullRange, cl::NDRange(height_));
      setArgs(scan_rows_, values, width_, cl::Local(row_group_ * sizeof(cl_float)));
      queue.enqueueNDRangeKernel(scan_rows_, cl::NullRange, rows, cl::NDRange(row_group_));
      if (two_dimensional_) {
        setArgs(scan_columns_, values, width_, height_);
        queue.enqueueNDRangeKernel(scan_columns_, cl::NullRange, cl::NDRange(width_));
      }
    }
    if (!detrend_) return;
    for (cl::Kernel* correction : {&subtract_fit_, &scale_}) {
      setArgs(row_sums_, values, width_, sums_, cl::Local(row_group_ * sizeof(cl_float4)));
      queue.enqueueNDRangeKernel(row_sums_, cl::NullRange, rows, cl::NDRange(row_group_));
      if (two_dimensional_) {
        setArgs(frame_sums_, sums_, height_);
        queue.enqueueNDRangeKernel(frame_sums_, cl::NullRange, cl::NDRange(1));
      }
      setArgs(*correction, values, width_, height_, sums_, two_dimensional_);
      queue.enqueueNDRangeKernel(*correction, cl::NullRange, pixels);
    }
  }

  // Without de-trending the values grow with the distance from the origin: three standard
  // deviations at the far end. There f^(0) weighs random(t) by C(x - t + n - 1, n - 1), in 2D
  // by that product along both axes; white noise has variance 1/3.
  std::optional<Range> displayRange() const override {
    if (detrend_) return std::nullopt;
    auto squaredWeights = [&](int length) {
      double sum = 0;
      for (int distance = 0; distance < length; ++distance) {
        const double weight = std::exp(std::lgamma(distance + order_) - std::lgamma(order_) -
                                       std::lgamma(distance + 1));
        sum += weight * weight;
      }
      return sum;
    };
    const double variance =
        squaredWeights(width_) * (two_dimensional_ ? squaredWeights(height_) : 1.0) / 3.0;
    const auto bound = static_cast<float>(3.0 * std::sqrt(variance));
    return Range{-bound, bound};
  }

 private:
  Device::Impl& device_;
  cl_int width_, height_;
  cl_uint seed_;
  cl_int two_dimensional_;
  int order_;
  bool detrend_;
  cl::Kernel white_, initial_, scan_rows_, scan_columns_, row_sums_, frame_sums_, subtract_fit_,
      scale_;
  std::size_t row_group_ = 1;
  cl::Buffer sums_;
};

}  // namespace

std::unique_ptr<WholeImageStage> makeIntegralStage(const WholeImageContext& context) {
  return std::make_unique<IntegralStage>(context);
}

}  // namespace noisefarm::detail
