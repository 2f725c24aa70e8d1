// SPDX-License-Identifier: Apache-2.0
// Fault injection as a decorator of a device's frame source, so that the scheduler's loop holds
// no test hooks: $NOISEFARM_FAULT's fail-after and slow faults (cl/fault_injection.h).
#pragma once

#include <memory>

#include "cl/fault_injection.h"
#include "noisefarm/frame_source.h"

namespace noisefarm::detail {

// `source` as `fault` makes it: it delivers `fault.fail_after` frames, then fails (what is
// submitted after them is lost with it), and each frame takes `fault.slow` times its time.
// `source` itself when there is no such fault.
std::unique_ptr<FrameSource> withFaults(std::unique_ptr<FrameSource> source, const Fault& fault);

}  // namespace noisefarm::detail
