// SPDX-License-Identifier: Apache-2.0
// Points for `noisefarm sample`: comma-separated coordinates, one point a line.
#include "commands/point_reader.h"

#include <fmt/format.h>

#include <cctype>
#include <charconv>
#include <cmath>
#include <string>
#include <string_view>

#include "noisefarm/error.h"

namespace noisefarm::cli {

namespace {

// Splits "a,b,c" into numbers; false when any field is not a finite number.
bool parseFields(std::string_view line, std::vector<double>& fields) {
  fields.clear();
  while (true) {
    std::size_t comma = line.find(',');
    std::string_view field = line.substr(0, comma);
    while (!field.empty() && (field.front() == ' ' || field.front() == '\t'))
      field.remove_prefix(1);
    while (!field.empty() &&
           (field.back() == ' ' || field.back() == '\t' || field.back() == '\r')) {
      field.remove_suffix(1);
    }
    if (!field.empty() && field.front() == '+') field.remove_prefix(1);
    double value = 0;
    auto [end, error] = std::from_chars(field.data(), field.data() + field.size(), value);
    if (field.empty() || error != std::errc() || end != field.data() + field.size() ||
        !std::isfinite(value)) {
      return false;
    }
    fields.push_back(value);
    if (comma == std::string_view::npos) return true;
    line.remove_prefix(comma + 1);
  }
}

// A CSV header's line: every field a name ("x", "y_1"), none of them a number's spelling
// ("inf", "nan", "1e309", "0x10"), so that no line of values is ever taken for one.
bool isHeader(std::string_view line) {
  while (true) {
    const std::size_t comma = line.find(',');
    std::string_view field = line.substr(0, comma);
    while (!field.empty() && field.front() == ' ') field.remove_prefix(1);
    while (!field.empty() && field.back() == ' ') field.remove_suffix(1);
    if (field.empty() || !std::isalpha(static_cast<unsigned char>(field.front()))) return false;
    for (const char c : field) {
      if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') return false;
    }
    std::string lower(field);
    for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (lower == "inf" || lower == "infinity" || lower == "nan") return false;
    if (comma == std::string_view::npos) return true;
    line.remove_prefix(comma + 1);
  }
}

// Reads the next line of `in` into `line`, stopping one byte past kMaxLineBytes (an error: the
// rest is not read). False at the end of the input.
bool readLine(std::istream& in, std::string& line) {
  line.clear();
  std::streambuf& buffer = *in.rdbuf();
  bool any = false;
  for (int c = buffer.sbumpc(); c != std::char_traits<char>::eof(); c = buffer.sbumpc()) {
    any = true;
    if (c == '\n') return true;
    line += static_cast<char>(c);
    if (line.size() > kMaxLineBytes) return true;
  }
  return any;
}

// What an error shows of a line: its start, escaped.
std::string excerpt(std::string_view text) {
  constexpr std::size_t kShown = 80;
  return printable(text.substr(0, kShown)) + (text.size() > kShown ? "..." : "");
}

}  // namespace

std::vector<double> readPoints(std::istream& in, int& dimensions) {
  std::vector<double> coordinates;
  std::vector<double> fields;
  std::string line;
  std::int64_t line_number = 0;
  bool first = true;
  dimensions = 0;
  while (readLine(in, line)) {
    ++line_number;
    if (line.size() > kMaxLineBytes) {
      throw JobError(fmt::format("stdin:{}", line_number), "point",
                     fmt::format("'{}' is longer than the {} bytes a point's line may have",
                                 excerpt(line), kMaxLineBytes));
    }
    std::string_view text = line;
    while (!text.empty() && (text.back() == '\r' || text.back() == ' ')) text.remove_suffix(1);
    if (text.empty() || text.front() == '#') continue;
    const bool numeric = parseFields(text, fields);
    const bool was_first = first;
    first = false;
    if (!numeric) {
      if (was_first && isHeader(text)) continue;  // "x,y,z"
      throw JobError(
          fmt::format("stdin:{}", line_number), "point",
          fmt::format("'{}' is not 1 to 4 comma-separated finite numbers", excerpt(text)));
    }
    const int count = static_cast<int>(fields.size());
    if (count > 4) {
      throw JobError(fmt::format("stdin:{}", line_number), "point",
                     fmt::format("{} coordinates; noise has 1 to 4 dimensions", count));
    }
    if (dimensions == 0) dimensions = count;
    if (count != dimensions) {
      throw JobError(fmt::format("stdin:{}", line_number), "point",
                     fmt::format("{} coordinates, but earlier points have {}", count, dimensions));
    }
    if (std::int64_t(coordinates.size() / std::size_t(dimensions)) >= kMaxPoints) {
      throw JobError(fmt::format("stdin:{}", line_number), "point",
                     fmt::format("more than {} points: sample them in parts", kMaxPoints));
    }
    coordinates.insert(coordinates.end(), fields.begin(), fields.end());
  }
  return coordinates;
}

}  // namespace noisefarm::cli
