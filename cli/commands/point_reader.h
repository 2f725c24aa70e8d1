// Points for `noisefarm sample`, read from text as users and scripts write them.
#pragma once

#include <istream>
#include <vector>

namespace noisefarm::cli {

// Reads one point a line, its 1 to 4 coordinates comma-separated finite numbers: '#' lines and
// blank lines are skipped, and so is a first line of names alone (a CSV header: "x,y,z"); any
// other line that does not parse is an error, never skipped. Every point must have as many
// coordinates as the first; sets `dimensions` to that number (0 when there is no point).
// Throws JobError naming the line.
std::vector<double> readPoints(std::istream& in, int& dimensions);

}  // namespace noisefarm::cli
