// SPDX-License-Identifier: Apache-2.0
// Formatting of content hashes.
#include "core/hash.h"

#include <fmt/format.h>

namespace noisefarm::detail {

std::string hexDigits(std::uint64_t value) { return fmt::format("{:016x}", value); }

}  // namespace noisefarm::detail
