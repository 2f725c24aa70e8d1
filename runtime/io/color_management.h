// SPDX-License-Identifier: Apache-2.0
// OpenColorIO, where the build has it: the colour spaces, displays and views of the config that
// $OCIO names, the conversion of frames into a colour space, and the view transform previews go
// through. Rendered values are the config's scene_linear role (noisefarm renders linear light).
#pragma once

#include <optional>
#include <string>

#include "noisefarm/frame_buffer.h"
#include "noisefarm/output.h"

namespace noisefarm::detail {

// Whether this build can manage colour (it was built with OpenColorIO).
bool colorManagementBuilt();

// Check a name against the config, throwing JobError at `where` for `key` with the names the
// config has (or why there is no config: $OCIO unset, unreadable, no OpenColorIO).
void checkColorSpace(const std::string& colorspace, const std::string& where,
                     const std::string& key);
// `display` empty: the config's default; returns the display it resolved to.
std::string checkDisplay(const std::string& display, const std::string& where,
                         const std::string& key);
// `view` empty: the display's default; returns the view it resolved to.
std::string checkView(const std::string& display, const std::string& view, const std::string& where,
                      const std::string& key);

// The colours of `image` (premultiplied RGB; alpha and other channels are left as they are)
// converted from the scene_linear role to `colorspace`, in place.
void convertToColorSpace(FrameBuffer& image, const std::string& colorspace);

// The colour space's primaries and white as CIE xy, through the config's
// cie_xyz_d65_interchange role; none where the config has no such role.
std::optional<Chromaticities> chromaticitiesOf(const std::string& colorspace);

// `rgb` (count pixels, 3 floats each) in `tone.colorspace` (empty: scene_linear) through
// `tone.display`'s `tone.view`, in place: display code values in [0, 1].
void applyView(float* rgb, std::size_t count, const PreviewTone& tone);

}  // namespace noisefarm::detail
