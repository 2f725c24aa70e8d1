// SPDX-License-Identifier: Apache-2.0
// FNV-1a 64: a small, stable content hash for job identities and program cache keys (not for
// security: nothing here needs resistance to chosen inputs).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace noisefarm::detail {

constexpr std::uint64_t fnv1a64(std::string_view text, std::uint64_t hash = 0xcbf29ce484222325ull) {
  for (unsigned char c : text) {
    hash ^= c;
    hash *= 0x100000001b3ull;
  }
  return hash;
}

std::string hexDigits(std::uint64_t value);  // 16 lowercase hex digits

}  // namespace noisefarm::detail
