// SPDX-License-Identifier: Apache-2.0
// Midpoint displacement's stage: the cell corners, then per level a diamond and a square pass
// (2D) or a midpoint pass (1D), each followed by its random addition, then the crop to the frame.
#include <cmath>

#include "render/stages/whole_image_stage.h"

namespace noisefarm::detail {
namespace {

// The smallest power of two >= n.
int powerOfTwoAtLeast(int n) {
  int p = 1;
  while (p < n) p *= 2;
  return p;
}

class MidpointStage final : public WholeImageStage {
 public:
  explicit MidpointStage(const WholeImageContext& c)
      : device_(c.device),
        width_(c.width),
        height_(c.height),
        seed_(c.spec.seed),
        two_dimensional_(c.spec.dimensions == 2),
        hurst_(std::get<double>(c.spec.params.at("hurst"))) {
    const int shorter = two_dimensional_ ? std::min(width_, height_) : width_;
    cell_ = powerOfTwoAtLeast(std::max(1, shorter - 1));
    cells_x_ = std::max(1, (width_ - 1 + cell_ - 1) / cell_);
    cells_y_ = two_dimensional_ ? std::max(1, (height_ - 1 + cell_ - 1) / cell_) : 0;
    grid_width_ = cells_x_ * cell_ + 1;
    grid_height_ = two_dimensional_ ? cells_y_ * cell_ + 1 : height_;
    const std::size_t bytes =
        static_cast<std::size_t>(grid_width_) * static_cast<std::size_t>(grid_height_) * 4;
    device_.checkAllocation(bytes, "midpoint displacement's power-of-two grid", width_, height_);
    grid_ = device_.buffer(CL_MEM_READ_WRITE, bytes, "midpoint displacement's grid");
    corners_ = cl::Kernel(c.program, "midpoint_corners");
    diamond_ = cl::Kernel(c.program, "midpoint_diamond");
    square_ = cl::Kernel(c.program, "midpoint_square");
    line_ = cl::Kernel(c.program, "midpoint_line");
    add_ = cl::Kernel(c.program, "midpoint_add");
    crop_ = cl::Kernel(c.program, "midpoint_crop");
  }

  // The random addition of one sub-step to the lattice of `points_x` x `points_y` points.
  void add(std::size_t points_x, std::size_t points_y, cl_int spacing_x, cl_int spacing_y,
           cl_int diagonal, double deviation, cl_int substep, cl_int frame) {
    setArgs(add_, grid_, grid_width_, spacing_x, spacing_y, diagonal,
            static_cast<cl_float>(deviation), substep, frame, seed_);
    device_.queue.enqueueNDRangeKernel(add_, cl::NullRange, cl::NDRange(points_x, points_y));
  }

  void enqueue(const cl::Buffer& values, std::int64_t frame, double, int, int) override {
    cl::CommandQueue& queue = device_.queue;
    const auto frame_number = static_cast<cl_int>(frame);
    const auto rows = static_cast<std::size_t>(height_);
    setArgs(corners_, grid_, grid_width_, cell_, two_dimensional_ ? cell_ : 1, frame_number, seed_);
    queue.enqueueNDRangeKernel(
        corners_, cl::NullRange,
        cl::NDRange(cells_x_ + 1,
                    two_dimensional_ ? static_cast<std::size_t>(cells_y_) + 1 : rows));
    // Successive random additions (kernels/whole_image/midpoint.cl): each sub-step's deviation
    // is k times its spacing relative to the cell, to the power H.
    const auto rows_of = [](int extent, int spacing) {
      return static_cast<std::size_t>((extent - 1) / spacing) + 1;
    };
    cl_int substep = 0;
    for (int step = cell_; step >= 2; step /= 2) {
      const int reach = step / 2;
      const auto squares_x = static_cast<std::size_t>((grid_width_ - 1) / step);
      if (!two_dimensional_) {
        setArgs(line_, grid_, grid_width_, step);
        queue.enqueueNDRangeKernel(line_, cl::NullRange, cl::NDRange(squares_x, rows));
        add(rows_of(grid_width_, reach), rows, reach, 1, 0,
            std::sqrt(1.0 - std::pow(2.0, 2.0 * hurst_ - 2.0)) *
                std::pow(double(reach) / cell_, hurst_),
            ++substep, frame_number);
        continue;
      }
      const double k = std::sqrt(1.0 - std::pow(2.0, hurst_ - 1.0));
      const auto squares_y = static_cast<std::size_t>((grid_height_ - 1) / step);
      setArgs(diamond_, grid_, grid_width_, step);
      queue.enqueueNDRangeKernel(diamond_, cl::NullRange, cl::NDRange(squares_x, squares_y));
      add(rows_of(grid_width_, reach), rows_of(grid_height_, reach), reach, reach, 1,
          k * std::pow(std::sqrt(2.0) * reach / cell_, hurst_), ++substep, frame_number);
      setArgs(square_, grid_, grid_width_, grid_height_, step);
      queue.enqueueNDRangeKernel(square_, cl::NullRange,
                                 cl::NDRange(squares_x + 1, 2 * squares_y + 1));
      add(rows_of(grid_width_, reach), rows_of(grid_height_, reach), reach, reach, 0,
          k * std::pow(double(reach) / cell_, hurst_), ++substep, frame_number);
    }
    setArgs(crop_, grid_, grid_width_, values, width_);
    queue.enqueueNDRangeKernel(crop_, cl::NullRange, cl::NDRange(width_, rows));
  }

 private:
  Device::Impl& device_;
  cl_int width_, height_;
  cl_uint seed_;
  bool two_dimensional_;
  double hurst_;
  cl_int cell_ = 1, cells_x_ = 1, cells_y_ = 1, grid_width_ = 1, grid_height_ = 1;
  cl::Buffer grid_;
  cl::Kernel corners_, diamond_, square_, line_, add_, crop_;
};

}  // namespace

std::unique_ptr<WholeImageStage> makeMidpointStage(const WholeImageContext& context) {
  return std::make_unique<MidpointStage>(context);
}

}  // namespace noisefarm::detail
