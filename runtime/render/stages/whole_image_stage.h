// SPDX-License-Identifier: Apache-2.0
// The host side of whole-image noises: each prepares, once per renderer, the buffers and kernels
// (filters, scans, FFTs) that compute a whole frame of values on the frame's pixel lattice.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string_view>

#include "cl/device_impl.h"
#include "noisefarm/pattern.h"

namespace noisefarm::detail {

// What a stage is prepared with. `program` is the pattern's program: the noise's kernel file
// with the frame passes of kernels/frame.cl. `band_rows` < `height` when the frame does not fit
// the device at once: a stage that bands() prepares for bands of that many rows. `tiles`: a
// field whose noise's NoiseInfo::field_tiles says it repeats across its edges, which a stage
// whose frames do not by themselves (convolution) makes them do.
struct WholeImageContext {
  Device::Impl& device;
  const cl::Program& program;
  const NoiseSpec& spec;
  int width;
  int height;
  int band_rows;
  bool tiles = false;
};

class WholeImageStage {
 public:
  virtual ~WholeImageStage() = default;
  // Enqueues the computation of rows [first_row, first_row + rows) of frame `frame` (at `time`
  // seconds) into `values`: width floats a row, rows tightly packed, raw (not normalised). The
  // rows are the whole frame unless the stage bands(). Does not wait for it.
  virtual void enqueue(const cl::Buffer& values, std::int64_t frame, double time, int first_row,
                       int rows) = 0;
  // Whether the stage computes any band of rows by itself (a filter with halos can; FFTs,
  // scans and subdivisions need the whole frame).
  virtual bool bands() const { return false; }
  // Where almost all values of this frame size lie, when that depends on the size (sums that
  // grow with it); empty: the registry's display range.
  virtual std::optional<Range> displayRange() const { return std::nullopt; }
};

using Params = std::map<std::string, Value>;  // a noise's parameters, as NoiseSpec holds them

// Sets a kernel's arguments, in order.
template <class... Args>
void setArgs(cl::Kernel& kernel, const Args&... args) {
  cl_uint index = 0;
  (kernel.setArg(index++, args), ...);
}

// `size` rounded up to a whole number of groups of `group`.
inline std::size_t roundUp(std::size_t size, std::size_t group) {
  return (size + group - 1) / group * group;
}

// Each stage, prepared for `context` (its own file).
std::unique_ptr<WholeImageStage> makeColoredStage(const WholeImageContext& context);
std::unique_ptr<WholeImageStage> makeConvolutionStage(const WholeImageContext& context);
std::unique_ptr<WholeImageStage> makeIntegralStage(const WholeImageContext& context);
std::unique_ptr<WholeImageStage> makeMidpointStage(const WholeImageContext& context);
std::unique_ptr<WholeImageStage> makeSpectralStage(const WholeImageContext& context);

// The stage that NoiseInfo::stage names (stage_list.cpp), prepared for `context`.
std::unique_ptr<WholeImageStage> makeWholeImageStage(std::string_view name,
                                                     const WholeImageContext& context);

}  // namespace noisefarm::detail
