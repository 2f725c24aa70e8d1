// SPDX-License-Identifier: Apache-2.0
// Reading files that others may have written (job files, cache entries) with a bound on what is
// read, whatever the file claims to hold.
#pragma once

#include <cstddef>
#include <string>

namespace noisefarm::detail {

// The bytes of the open file `fd` from where it stands, at most `max_bytes`: fewer where the
// file ends first or a read fails.
std::string readUpTo(int fd, std::size_t max_bytes);

}  // namespace noisefarm::detail
