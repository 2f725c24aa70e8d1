// SPDX-License-Identifier: Apache-2.0
// Golden CSV reading.
#include "support/golden.h"

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace noisefarm::test {

GoldenTable readGolden(const std::string& name) {
  // A suite run from another checkout (NOISEFARM_TEST_SOURCE_DIR) reads that checkout's copies.
  const char* source_dir = std::getenv("NOISEFARM_TEST_SOURCE_DIR");
  const std::string path =
      (source_dir != nullptr ? std::string(source_dir) + "/tests/golden" : NOISEFARM_GOLDEN_DIR) +
      "/" + name;
  std::ifstream file(path);
  if (!file) throw std::runtime_error("cannot open golden file " + path);
  GoldenTable table;
  std::string line;
  bool header_seen = false;
  while (std::getline(file, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (!header_seen) {
      header_seen = true;
      continue;
    }
    std::vector<double> fields;
    std::stringstream row(line);
    std::string field;
    while (std::getline(row, field, ',')) fields.push_back(std::stod(field));
    const int dims = static_cast<int>(fields.size()) - 1;
    if (table.dimensions == 0) table.dimensions = dims;
    if (dims != table.dimensions || dims < 1) throw std::runtime_error("bad row in " + path);
    table.points.insert(table.points.end(), fields.begin(), fields.end() - 1);
    table.values.push_back(fields.back());
  }
  return table;
}

}  // namespace noisefarm::test
