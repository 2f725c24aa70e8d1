// SPDX-License-Identifier: Apache-2.0
// Convolution noise's filter on the host, shared by its registry entry (range, checks) and its
// stage (render/stages/convolution_stage.cpp), which uploads it.
#pragma once

#include <map>
#include <string>

#include "noisefarm/range.h"
#include "noisefarm/schema.h"

namespace noisefarm::detail {

using Params = std::map<std::string, Value>;

// The filter as applied, rows top to bottom: a custom one divided by its sum when the job asks.
Matrix convolutionFilter(const Params& params);
// Whether the white noise filtered is gaussian (else uniform).
bool gaussianWhite(const Params& params);

Range convolutionRange(int dimensions, const Params& params);
Range convolutionDisplayRange(int dimensions, const Params& params);
void checkConvolution(const Params& params, const KeyPlace& place);

}  // namespace noisefarm::detail
