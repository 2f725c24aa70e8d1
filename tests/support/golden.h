// SPDX-License-Identifier: Apache-2.0
// Reads the golden reference CSV files (see tests/golden/README.md).
#pragma once

#include <string>
#include <vector>

namespace noisefarm::test {

struct GoldenTable {
  int dimensions = 0;
  std::vector<double> points;  // `dimensions` coordinates per row
  std::vector<double> values;
};

// Reads NOISEFARM_GOLDEN_DIR/<name> (or $NOISEFARM_TEST_SOURCE_DIR/tests/golden/<name>): a '#'
// comment line, a header line, then rows "x[,y[,z[,w]]],value". Throws when the file is missing or
// malformed.
GoldenTable readGolden(const std::string& name);

}  // namespace noisefarm::test
