// SPDX-License-Identifier: Apache-2.0
// Limits on job text checked before TOML parses it: toml11 parses nested arrays and inline
// tables recursively and long arrays in quadratic time, so a small hostile file could overflow
// the stack or take minutes (docs/reliability.md, "Limits").
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace noisefarm::detail {

inline constexpr std::size_t kMaxJobBytes = std::size_t{1} << 20;  // a job file, 1 MiB
// Arrays and inline tables inside each other; and, apart, the tables one dotted key or table
// header names ([pattern.source.displacement]: 3).
inline constexpr int kMaxTomlNesting = 32;
inline constexpr std::size_t kMaxTomlArrayItems = 4096;  // items of one array or inline table

// Throws JobError naming source:line and the limit when `text` is larger, nests deeper (arrays,
// inline tables, or the tables of one dotted key or header) or holds a longer array or inline
// table than the limits above. Strings and comments are skipped, so a
// bracket inside them counts for nothing.
void checkTomlBounds(std::string_view text, const std::string& source);

}  // namespace noisefarm::detail
