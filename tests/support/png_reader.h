// SPDX-License-Identifier: Apache-2.0
// PNG files read back as 8-bit RGB, to test the previews and figures noisefarm writes.
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

namespace noisefarm::test {

// A PNG's width, height and 8-bit RGB pixels; zero size when it cannot be read.
struct Png {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;
};

Png readPng(const std::filesystem::path& path);

}  // namespace noisefarm::test
