// SPDX-License-Identifier: Apache-2.0
// Text outputs: the pattern's values for plotting ("x,value" lines for a one-row frame, a 1D
// signal; else one line of comma-separated values per row, top to bottom), and whole text files
// written and read.
#include <fmt/format.h>

#include "core/atomic_file.h"
#include "core/bounded_read.h"
#include "noisefarm/error.h"
#include "noisefarm/output.h"

namespace noisefarm {

void writeCsv(const std::filesystem::path& path, const FrameBuffer& image) {
  if (image.values.empty()) {
    throw Error(fmt::format("{}: the frame was rendered without its values", path.string()),
                ExitCode::kOutputFailure);
  }
  detail::AtomicFile file(path);
  fmt::memory_buffer text;
  auto flush = [&] {
    file.write(text.data(), text.size());
    text.clear();
  };
  if (image.height == 1) {
    fmt::format_to(std::back_inserter(text), "x,value\n");
    for (int x = 0; x < image.width; ++x) {
      fmt::format_to(std::back_inserter(text), "{},{:.9g}\n", x, image.value(x, 0));
      if (text.size() > (1 << 16)) flush();
    }
  } else {
    for (int y = 0; y < image.height; ++y) {
      for (int x = 0; x < image.width; ++x) {
        fmt::format_to(std::back_inserter(text), "{}{:.9g}", x ? "," : "", image.value(x, y));
      }
      text.push_back('\n');
      if (text.size() > (1 << 16)) flush();
    }
  }
  flush();
  file.commit();
}

void checkReplaceable(const std::filesystem::path& path) { detail::checkReplaceable(path); }

void writeTextFile(const std::filesystem::path& path, std::string_view text, bool executable) {
  detail::AtomicFile file(path, executable ? 0777 : 0666);
  file.write(text.data(), text.size());
  file.commit();
}

std::string readTextFile(const std::filesystem::path& path, std::size_t max_bytes) {
  const detail::RegularFile file(path);
  if (!file.ok()) {
    throw JobError("", path.string(), fmt::format("the file {}", file.problem()));
  }
  if (file.size() > max_bytes) {
    throw JobError("", path.string(),
                   fmt::format("holds {} bytes, more than the {} it may", file.size(), max_bytes));
  }
  // One byte past the limit: a file that grew since is refused too.
  std::string text = detail::readUpTo(file.fd(), max_bytes + 1);
  if (text.size() > max_bytes) {
    throw JobError("", path.string(),
                   fmt::format("holds more than the {} bytes it may", max_bytes));
  }
  return text;
}

}  // namespace noisefarm
