// SPDX-License-Identifier: Apache-2.0
// Images a pattern reads (warp sources, emitter masks): one channel of a PNG or OpenEXR file as
// linear-light floats, placed in noise space by the node that reads it.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "noisefarm/schema.h"

namespace noisefarm {

enum class ImageChannel { kLuminance, kRed, kGreen, kBlue, kAlpha };

struct InputImage {
  std::string path;  // as written in the job, for messages
  int width = 0;
  int height = 0;
  // width * height, row 0 at the top; empty for a whole-image noise's field, whose texels are
  // computed on the device for every frame (patternFields in pattern.h)
  std::vector<float> texels;

  float texel(int x, int y) const { return texels[static_cast<std::size_t>(y) * width + x]; }
};

// The channel names a job may give, in ImageChannel's order: luminance | red | green | blue |
// alpha.
const std::vector<std::string>& imageChannelNames();

// Reads one channel of `file` by its extension (.png, .exr). PNG is decoded to linear light
// (its sRGB or gAMA transfer undone), colour premultiplied by alpha as noisefarm's own EXRs
// are; luminance is Rec. 709's 0.2126 R + 0.7152 G + 0.0722 B. An EXR without alpha reads as
// opaque. At most `max_pixels`. Throws JobError naming `key` of `place` with the reason.
InputImage readInputImage(const std::filesystem::path& file, ImageChannel channel,
                          std::int64_t max_pixels, const KeyPlace& place, const std::string& key);

}  // namespace noisefarm
