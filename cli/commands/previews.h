// SPDX-License-Identifier: Apache-2.0
// What `render` and `preview` say of a render session: warnings on stderr, each preview written
// on stdout.
#pragma once

#include "commands/commands.h"
#include "noisefarm/render_session.h"

namespace noisefarm::cli {

// `plan` with warnings on stderr and each preview written named on stdout unless --quiet.
SessionOptions sessionReporting(const GlobalOptions& global, SessionOptions plan = {});

}  // namespace noisefarm::cli
