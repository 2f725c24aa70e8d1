// SPDX-License-Identifier: Apache-2.0
// SIGINT, SIGTERM and SIGHUP as a request to stop a render cleanly.
#pragma once

#include <cstddef>

namespace noisefarm::cli {

// From now on the first SIGINT, SIGTERM or SIGHUP stops a render cleanly (the frames rendered are
// written, no file is left half-written), within a second: past it (a program build, a long
// frame) the process ends there, its temporaries removed. One that comes a second or more later
// ends the process at once.
void catchStopSignals();

// 0 until a stop signal came, then its number.
int stopSignal();

// Says on stderr which signal stopped a render after `rendered` of `total` frames; returns the
// exit code that says it (128 + the signal's number).
int reportStop(std::size_t rendered, std::size_t total);

}  // namespace noisefarm::cli
