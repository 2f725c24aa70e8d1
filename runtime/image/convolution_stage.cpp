// Convolution noise's stage: white noise with a halo, then `iterations` local-memory filter
// passes ping-ponging between two scratch buffers, the last one into the frame. The white noise
// is defined everywhere, so any band of rows is computed exactly from its own halo.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "image/image_stage.h"
#include "noisefarm/error.h"

namespace noisefarm::detail {
namespace {

constexpr int kTile = 16;  // CONVOLUTION_TILE of kernels/image/convolution.cl

// The filter the parameters choose, rows top to bottom, before the weights are normalised.
Matrix chosenFilter(const Params& params) {
  const auto& filter = std::get<std::string>(params.at("filter"));
  if (filter == "box") return Matrix(3, std::vector<double>(3, 1.0 / 9.0));
  if (filter == "lecture") {
    Matrix k = {
        {0, 0, 5, 0, 0}, {0, 1, 10, 1, 0}, {1, 2, 10, 2, 1}, {0, 1, 10, 1, 0}, {0, 0, 5, 0, 0}};
    for (auto& row : k) {
      for (double& w : row) w /= 55.0;
    }
    return k;
  }
  if (filter == "gaussian") {
    const double sigma = std::get<double>(params.at("sigma"));
    const int radius = static_cast<int>(std::ceil(3.0 * sigma));
    Matrix k(2 * radius + 1, std::vector<double>(2 * radius + 1));
    double sum = 0;
    for (int y = -radius; y <= radius; ++y) {
      for (int x = -radius; x <= radius; ++x) {
        sum += k[y + radius][x + radius] = std::exp(-(x * x + y * y) / (2 * sigma * sigma));
      }
    }
    for (auto& row : k) {
      for (double& w : row) w /= sum;
    }
    return k;
  }
  return std::get<Matrix>(params.at("weights"));
}

double weightSum(const Matrix& k) {
  double sum = 0;
  for (const auto& row : k) sum = std::accumulate(row.begin(), row.end(), sum);
  return sum;
}

// The filter as applied: a custom one divided by its sum when the job asks.
Matrix filterOf(const Params& params) {
  Matrix k = chosenFilter(params);
  if (std::get<std::string>(params.at("filter")) == "custom" &&
      std::get<bool>(params.at("normalize_weights"))) {
    const double sum = weightSum(k);
    for (auto& row : k) {
      for (double& w : row) w /= sum;
    }
  }
  return k;
}

// The filter applied `iterations` times, as one kernel: K * K * ... * K.
Matrix repeatedFilter(const Params& params) {
  const Matrix k = filterOf(params);
  Matrix total = k;
  for (std::int64_t n = 1; n < std::get<std::int64_t>(params.at("iterations")); ++n) {
    Matrix next(total.size() + k.size() - 1,
                std::vector<double>(total[0].size() + k[0].size() - 1, 0.0));
    for (std::size_t y = 0; y < total.size(); ++y) {
      for (std::size_t x = 0; x < total[0].size(); ++x) {
        for (std::size_t j = 0; j < k.size(); ++j) {
          for (std::size_t i = 0; i < k[0].size(); ++i) next[y + j][x + i] += total[y][x] * k[j][i];
        }
      }
    }
    total = std::move(next);
  }
  return total;
}

bool gaussianWhite(const Params& params) {
  return std::get<std::string>(params.at("distribution")) == "gaussian";
}

class ConvolutionStage final : public ImageStage {
 public:
  explicit ConvolutionStage(const ImageStageContext& c)
      : device_(c.device), width_(c.width), band_rows_(c.band_rows), seed_(c.spec.seed) {
    const Params& params = c.spec.params;
    const Matrix k = filterOf(params);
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
            static_cast<cl_int>(frame), seed_, distribution_);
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
  int radius_x_ = 0, radius_y_ = 0, passes_ = 1;
  cl_int distribution_ = 0;
  cl::Buffer weights_;
  cl::Buffer scratch_[2];
  cl::Kernel white_, pass_;
};

}  // namespace

std::unique_ptr<ImageStage> makeConvolutionStage(const ImageStageContext& context) {
  return std::make_unique<ConvolutionStage>(context);
}

// A bound: |sum of K^n w| <= (sum |K|)^n max |w|, the largest white value being 1 (uniform) or
// 5.77 (gaussian, see kernels/noise/white.cl).
Range convolutionRange(int, const Params& params) {
  double absolute = 0;
  for (const auto& row : filterOf(params)) {
    for (double w : row) absolute += std::fabs(w);
  }
  const double bound =
      std::pow(absolute, static_cast<double>(std::get<std::int64_t>(params.at("iterations")))) *
      (gaussianWhite(params) ? 5.77 : 1.0);
  return {static_cast<float>(-bound), static_cast<float>(bound)};
}

// Three standard deviations: the variance of white noise times the sum of the squared weights
// of the repeated filter.
Range convolutionDisplayRange(int, const Params& params) {
  double squares = 0;
  for (const auto& row : repeatedFilter(params)) {
    for (double w : row) squares += w * w;
  }
  const double sigma = std::sqrt(squares * (gaussianWhite(params) ? 1.0 : 1.0 / 3.0));
  return {static_cast<float>(-3 * sigma), static_cast<float>(3 * sigma)};
}

void checkConvolution(const Params& params, const std::string& prefix) {
  if (std::get<std::string>(params.at("filter")) != "custom") return;
  const auto& k = std::get<Matrix>(params.at("weights"));
  if (k.size() % 2 == 0 || k[0].size() % 2 == 0) {
    throw JobError("", prefix + "weights",
                   fmt::format("the kernel is {}x{} (columns x rows): both must be odd, so that "
                               "it has a centre pixel",
                               k[0].size(), k.size()));
  }
  if (std::get<bool>(params.at("normalize_weights")) && std::fabs(weightSum(k)) < 1e-12) {
    throw JobError("", prefix + "weights",
                   "the weights sum to 0, so they cannot be normalised; set normalize_weights = "
                   "false");
  }
}

}  // namespace noisefarm::detail
