// The whole-image stages by the names their noises' registry entries give them.
#include <fmt/format.h>

#include <stdexcept>

#include "render/stages/image_stage.h"

namespace noisefarm::detail {

std::unique_ptr<ImageStage> makeImageStage(std::string_view name,
                                           const ImageStageContext& context) {
  using Make = std::unique_ptr<ImageStage> (*)(const ImageStageContext&);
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
