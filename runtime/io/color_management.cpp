// SPDX-License-Identifier: Apache-2.0
// OpenColorIO behind io/color_management.h; without it, every name is refused up front.
#include "io/color_management.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cstdlib>
#include <functional>
#include <mutex>
#include <vector>

#include "noisefarm/error.h"

#ifdef NOISEFARM_HAS_OCIO
#include <OpenColorIO/OpenColorIO.h>
namespace OCIO = OCIO_NAMESPACE;
#endif

namespace noisefarm {
namespace detail {

#ifdef NOISEFARM_HAS_OCIO
namespace {

// The config $OCIO names, read once per value of $OCIO; its error, where it has none.
struct LoadedConfig {
  std::string path;
  OCIO::ConstConfigRcPtr config;
  std::string error;
};

const LoadedConfig& loadedConfig() {
  static std::mutex mutex;
  static LoadedConfig loaded{"\n", nullptr, ""};
  const std::lock_guard lock(mutex);
  const char* variable = std::getenv("OCIO");
  const std::string path = variable != nullptr ? variable : "";
  if (path == loaded.path) return loaded;
  loaded = {path, nullptr, ""};
  if (path.empty()) {
    loaded.error = "needs an OpenColorIO config: set $OCIO to its config.ocio";
    return loaded;
  }
  try {
    OCIO::ConstConfigRcPtr config = OCIO::Config::CreateFromFile(path.c_str());
    config->validate();
    if (config->getColorSpace(OCIO::ROLE_SCENE_LINEAR) == nullptr) {
      loaded.error = fmt::format(
          "the OpenColorIO config {} has no scene_linear role, the colour "
          "space noisefarm renders in",
          printable(path));
      return loaded;
    }
    loaded.config = config;
  } catch (const OCIO::Exception& error) {
    loaded.error = fmt::format("the OpenColorIO config $OCIO={} cannot be used: {}",
                               printable(path), printable(error.what()));
  }
  return loaded;
}

OCIO::ConstConfigRcPtr configFor(const std::string& where, const std::string& key) {
  const LoadedConfig& loaded = loadedConfig();
  if (loaded.config == nullptr) throw JobError(where, key, loaded.error);
  return loaded.config;
}

// The config for the conversions: parsing the job checked every name they use against it.
OCIO::ConstConfigRcPtr checkedConfig() { return configFor("", "$OCIO"); }

std::vector<std::string> names(int count, const std::function<const char*(int)>& name) {
  std::vector<std::string> all;
  all.reserve(static_cast<std::size_t>(std::max(count, 0)));
  for (int i = 0; i < count; ++i) all.emplace_back(name(i));
  return all;
}

template <class Apply>
void applyProcessor(const OCIO::ConstProcessorRcPtr& processor, Apply apply) {
  try {
    apply(processor->getDefaultCPUProcessor());
  } catch (const OCIO::Exception& error) {
    throw Error(fmt::format("OpenColorIO: {}", error.what()), ExitCode::kRenderFailure);
  }
}

}  // namespace

bool colorManagementBuilt() { return true; }

}  // namespace detail

std::string openColorIoVersion() { return OCIO::GetVersion(); }

namespace detail {

void checkColorSpace(const std::string& colorspace, const std::string& where,
                     const std::string& key) {
  const OCIO::ConstConfigRcPtr config = configFor(where, key);
  if (config->getColorSpace(colorspace.c_str()) != nullptr) return;
  const std::vector<std::string> all = names(
      config->getNumColorSpaces(), [&](int i) { return config->getColorSpaceNameByIndex(i); });
  throw JobError(where, key,
                 fmt::format("no colour space {:?} in $OCIO's config; it has {}",
                             printable(colorspace), fmt::join(all, " | ")));
}

std::string checkDisplay(const std::string& display, const std::string& where,
                         const std::string& key) {
  const OCIO::ConstConfigRcPtr config = configFor(where, key);
  if (display.empty()) return config->getDefaultDisplay();
  const std::vector<std::string> all =
      names(config->getNumDisplays(), [&](int i) { return config->getDisplay(i); });
  if (std::find(all.begin(), all.end(), display) != all.end()) return display;
  throw JobError(where, key,
                 fmt::format("no display {:?} in $OCIO's config; it has {}", printable(display),
                             fmt::join(all, " | ")));
}

std::string checkView(const std::string& display, const std::string& view, const std::string& where,
                      const std::string& key) {
  const OCIO::ConstConfigRcPtr config = configFor(where, key);
  if (view.empty()) return config->getDefaultView(display.c_str());
  const std::vector<std::string> all = names(config->getNumViews(display.c_str()), [&](int i) {
    return config->getView(display.c_str(), i);
  });
  if (std::find(all.begin(), all.end(), view) != all.end()) return view;
  throw JobError(where, key,
                 fmt::format("no view {:?} of display {:?} in $OCIO's config; it has {}",
                             printable(view), printable(display), fmt::join(all, " | ")));
}

void convertToColorSpace(FrameBuffer& image, const std::string& colorspace) {
  const OCIO::ConstConfigRcPtr config = checkedConfig();
  applyProcessor(config->getProcessor(OCIO::ROLE_SCENE_LINEAR, colorspace.c_str()),
                 [&](const OCIO::ConstCPUProcessorRcPtr& cpu) {
                   // RGBA rows `pitch` pixels apart; alpha passes through.
                   constexpr std::ptrdiff_t kPixel = 4 * sizeof(float);
                   OCIO::PackedImageDesc pixels(image.rgba.data(), image.width, image.height, 4,
                                                OCIO::BIT_DEPTH_F32, sizeof(float), kPixel,
                                                kPixel * image.pitch);
                   cpu->apply(pixels);
                 });
}

std::optional<Chromaticities> chromaticitiesOf(const std::string& colorspace) {
  const OCIO::ConstConfigRcPtr config = checkedConfig();
  if (config->getColorSpace(OCIO::ROLE_INTERCHANGE_DISPLAY) == nullptr) return std::nullopt;
  std::optional<Chromaticities> result;
  applyProcessor(config->getProcessor(colorspace.c_str(), OCIO::ROLE_INTERCHANGE_DISPLAY),
                 [&](const OCIO::ConstCPUProcessorRcPtr& cpu) {
                   // Red, green, blue and white in the colour space, as XYZ, then as xy.
                   float xyz[4][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}};
                   float x[4];
                   float y[4];
                   for (int i = 0; i < 4; ++i) {
                     cpu->applyRGB(xyz[i]);
                     const float sum = xyz[i][0] + xyz[i][1] + xyz[i][2];
                     if (!(sum > 0)) return;  // not a light-linear space: no primaries
                     x[i] = xyz[i][0] / sum;
                     y[i] = xyz[i][1] / sum;
                   }
                   result = Chromaticities{x[0], y[0], x[1], y[1], x[2], y[2], x[3], y[3]};
                 });
  return result;
}

void applyView(float* rgb, std::size_t count, const PreviewTone& tone) {
  const OCIO::ConstConfigRcPtr config = checkedConfig();
  const std::string source = tone.colorspace.empty() ? OCIO::ROLE_SCENE_LINEAR : tone.colorspace;
  applyProcessor(config->getProcessor(source.c_str(), tone.display.c_str(), tone.view.c_str(),
                                      OCIO::TRANSFORM_DIR_FORWARD),
                 [&](const OCIO::ConstCPUProcessorRcPtr& cpu) {
                   OCIO::PackedImageDesc pixels(rgb, static_cast<long>(count), 1, 3);
                   cpu->apply(pixels);
                 });
}

#else

namespace {
[[noreturn]] void notBuilt(const std::string& where, const std::string& key) {
  throw JobError(where, key,
                 "this build of noisefarm has no OpenColorIO (build it with Debian's "
                 "libopencolorio-dev installed)");
}
}  // namespace

bool colorManagementBuilt() { return false; }

}  // namespace detail

std::string openColorIoVersion() { return ""; }

namespace detail {
void checkColorSpace(const std::string&, const std::string& where, const std::string& key) {
  notBuilt(where, key);
}
std::string checkDisplay(const std::string&, const std::string& where, const std::string& key) {
  notBuilt(where, key);
}
std::string checkView(const std::string&, const std::string&, const std::string& where,
                      const std::string& key) {
  notBuilt(where, key);
}
void convertToColorSpace(FrameBuffer&, const std::string&) { notBuilt("", "$OCIO"); }
std::optional<Chromaticities> chromaticitiesOf(const std::string&) { notBuilt("", "$OCIO"); }
void applyView(float*, std::size_t, const PreviewTone&) { notBuilt("", "$OCIO"); }

#endif

}  // namespace detail
}  // namespace noisefarm
