// SPDX-License-Identifier: Apache-2.0
// Points for `noisefarm sample`, read from text as users and scripts write them.
#pragma once

#include <cstddef>
#include <cstdint>
#include <istream>
#include <vector>

namespace noisefarm::cli {

// Reads one point a line, its 1 to 4 coordinates comma-separated finite numbers: '#' lines and
// blank lines are skipped, and so is a first line of names alone (a CSV header: "x,y,z"); any
// other line that does not parse is an error, never skipped. Every point must have as many
// coordinates as the first; sets `dimensions` to that number (0 when there is no point).
// Throws JobError naming the line.
std::vector<double> readPoints(std::istream& in, int& dimensions);

// What readPoints takes, so that no input can grow its memory without bound: a line of four
// numbers is under a hundred bytes; 2^24 points of four doubles are 512 MiB.
inline constexpr std::size_t kMaxLineBytes = 4096;
inline constexpr std::int64_t kMaxPoints = std::int64_t{1} << 24;

}  // namespace noisefarm::cli
