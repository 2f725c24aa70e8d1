// SPDX-License-Identifier: Apache-2.0
// The whole-image stages by the names their noises' registry entries give them.
#include <fmt/format.h>

#include <stdexcept>

#include "render/stages/whole_image_stage.h"

namespace noisefarm::detail {

std::unique_ptr<WholeImageStage> makeWholeImageStage(std::string_view name,
                                                     const WholeImageContext& context) {
  using Make = std::unique_ptr<WholeImageStage> (*)(const WholeImageContext&);
  static constexpr std::pair<std::string_view, Make> kStages[] = {
      {"colored", makeColoredStage},   {"convolution", makeConvolutionStage},
      {"integral", makeIntegralStage}, {"midpoint", makeMidpointStage},
      {"spectral", makeSpectralStage},
  };
  for (const auto& [stage_name, make] : kStages) {
    if (stage_name == name) return make(context);
  }
  throw std::logic_error(fmt::format("no whole-image stage is named \"{}\"", name));
}

}  // namespace noisefarm::detail
