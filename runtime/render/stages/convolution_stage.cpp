// SPDX-License-Identifier: Apache-2.0
// Convolution noise's stage: white noise with a halo, then `iterations` local-memory filter
// passes ping-ponging between two scratch buffers, the last one into the frame. The white noise
// is defined everywhere, so any band of rows is computed exactly from its own halo; as a field
// that tiles it repeats with the field, and so does the filtered field.
#include <algorithm>

#include "registries/convolution_filter.h"
#include "render/stages/whole_image_stage.h"

namespace noisefarm::detail {
namespace {

constexpr int kTile = 16;  // CONVOLUTION_TILE of kernels/whole_image/convolution.cl

class ConvolutionStage final : public WholeImageStage {
 public:
  explicit ConvolutionStage(const WholeImageContext& c)
      : device_(c.device),
        width_(c.width),
        band_rows_(c.band_rows),
        seed_(c.spec.seed),
        period_x_(c.tiles ? c.width : 0),
        period_y_(c.tiles ? c.height : 0) {
    const Params& params = c.spec.params;
    const Matrix k = convolutionFilter(params);
    radius_x_ = static_cast<int>(k[0].size() / 2);
    radius_y_ = static_cast<int>(k.size() / 2);
    passes_ = static_cast<int>(std::get<std::int64_t>(params.at("iterations")));
    distribution_ = gaussianWhite(params) ? 1 : 0;
    // Flipped, so the kernel's correlation is a convolution with K.
    std::vector<cl_float> flipped;
    for (const std::vector<double>& row : k) {
      for (const double w : row) flipped.push_back(static_cast<float>(w));
    }
    std::reverse(flipped.begin(), flipped.end());  // row-major: both axes at once
    const std::size_t largest = static_cast<std::size_t>(width_ + 2 * passes_ * radius_x_) *
                                static_cast<std::size_t>(band_rows_ + 2 * passes_ * radius_y_);
    device_.checkAllocation(largest * sizeof(cl_float), "convolution noise's halo", width_,
                            c.height);
    weights_ =
        device_.buffer(CL_MEM_READ_ONLY | CL_MEM_COPY_HOST_PTR, flipped.size() * sizeof(cl_float),
                       "convolution noise's kernel", flipped.data());
    for (cl::Buffer& scratch : scratch_) {
      scratch =
          device_.buffer(CL_MEM_READ_WRITE, largest * sizeof(cl_float), "convolution noise's halo");
    }
    white_ = cl::Kernel(c.program, "convolution_white");
    pass_ = cl::Kernel(c.program, "convolution_pass");
  }

  bool bands() const override { return true; }

  void enqueue(const cl::Buffer& values, std::int64_t frame, double, int first_row,
               int rows) override {
    const int halo_x = passes_ * radius_x_, halo_y = passes_ * radius_y_;
    const int window_width = width_ + 2 * halo_x, window_height = rows + 2 * halo_y;
    setArgs(white_, scratch_[0], window_width, window_height, -halo_x, first_row - halo_y,
            static_cast<cl_int>(frame), seed_, distribution_, period_x_, period_y_);
    device_.queue.enqueueNDRangeKernel(white_, cl::NullRange, grid(window_width, window_height),
                                       cl::NDRange(kTile, kTile));
    const std::size_t tile_floats =
        static_cast<std::size_t>(kTile + 2 * radius_x_) * (kTile + 2 * radius_y_);
    for (int pass = 0; pass < passes_; ++pass) {
      const int left = passes_ - pass - 1;  // radii of halo the output of this pass keeps
      const int out_width = width_ + 2 * left * radius_x_;
      const int out_height = rows + 2 * left * radius_y_;
      setArgs(pass_, scratch_[pass % 2], left == 0 ? values : scratch_[(pass + 1) % 2], out_width,
              out_height, weights_, radius_x_, radius_y_,
              cl::Local(tile_floats * sizeof(cl_float)));
      device_.queue.enqueueNDRangeKernel(pass_, cl::NullRange, grid(out_width, out_height),
                                         cl::NDRange(kTile, kTile));
    }
  }

 private:
  static cl::NDRange grid(int width, int height) {
    return {roundUp(static_cast<std::size_t>(width), kTile),
            roundUp(static_cast<std::size_t>(height), kTile)};
  }

  Device::Impl& device_;
  int width_, band_rows_;
  cl_uint seed_;
  cl_int period_x_, period_y_;  // of its white noise; 0: none
  int radius_x_ = 0, radius_y_ = 0, passes_ = 1;
  cl_int distribution_ = 0;
  cl::Buffer weights_;
  cl::Buffer scratch_[2];
  cl::Kernel white_, pass_;
};

}  // namespace

std::unique_ptr<WholeImageStage> makeConvolutionStage(const WholeImageContext& context) {
  return std::make_unique<ConvolutionStage>(context);
}

}  // namespace noisefarm::detail
