// SPDX-License-Identifier: Apache-2.0
// A single pass over TOML text that tracks only what the limits need (outside strings and
// comments): the brackets and braces of values, the depth they reach and the items each holds,
// and the dots of each dotted key and table header.
#include "job/toml_bounds.h"

#include <fmt/format.h>

#include <string>
#include <vector>

#include "noisefarm/error.h"

namespace noisefarm::detail {
namespace {

// The end of the string opening at `begin` (one past its closing quotes), or where an
// unterminated one-line string meets its line's end (TOML then reports it).
std::size_t stringEnd(std::string_view text, std::size_t begin) {
  const char quote = text[begin];
  const std::string triple(3, quote);
  const std::size_t width = text.substr(begin, 3) == triple ? 3 : 1;
  const std::string_view closing = std::string_view(triple).substr(0, width);
  for (std::size_t i = begin + width; i < text.size(); ++i) {
    if (quote == '"' && text[i] == '\\') {
      ++i;  // an escaped character, a quote included
      continue;
    }
    if (width == 1 && text[i] == '\n') return i;
    if (text.substr(i, width) == closing) return i + width;
  }
  return text.size();
}

}  // namespace

void checkTomlBounds(std::string_view text, const std::string& source) {
  if (text.size() > kMaxJobBytes) {
    throw JobError(source, "TOML",
                   fmt::format("more than {} bytes (1 MiB), the limit", kMaxJobBytes));
  }
  int line = 1;
  auto refuse = [&](const std::string& what) {
    throw JobError(fmt::format("{}:{}", source, line), "TOML",
                   fmt::format("{} deeper than {}, the limit", what, kMaxTomlNesting));
  };
  struct Open {
    char bracket;                // '[' an array, '{' an inline table
    std::size_t separators = 0;  // its commas
  };
  std::vector<Open> open;
  // Where a key is read (a line's start outside brackets, an inline table's start and each
  // item), and the dots of the dotted key or table header read: each is a table more.
  bool key = true;
  int dots = 0;
  // Table headers ([a.b], [[a]]) open at the start of a line; only values' brackets nest.
  bool line_start = true;
  int header_depth = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\n') {
      ++line;
      line_start = true;
      if (open.empty()) {
        key = true;
        dots = 0;
      }
      continue;
    }
    if (c == '#') {
      while (i + 1 < text.size() && text[i + 1] != '\n') ++i;
      continue;
    }
    if (c == '"' || c == '\'') {
      const std::size_t end = stringEnd(text, i);
      for (std::size_t j = i; j < end; ++j) line += text[j] == '\n' ? 1 : 0;
      i = end - 1;
      line_start = false;
      continue;
    }
    if (c == ' ' || c == '\t' || c == '\r') continue;
    const bool at_line_start = line_start;
    line_start = false;
    if (open.empty() && (c == '[' || c == ']') && (at_line_start || header_depth > 0)) {
      header_depth += c == '[' ? 1 : -1;
      continue;
    }
    if (c == '.' && (key || header_depth > 0)) {
      if (++dots > kMaxTomlNesting) refuse("dotted keys and table headers nest tables");
    } else if (c == '=') {
      key = false;
      dots = 0;
    } else if (c == '[' || c == '{') {
      open.push_back({c});
      if (open.size() > std::size_t(kMaxTomlNesting)) refuse("arrays and inline tables nest");
      key = c == '{';
      dots = 0;
    } else if (c == ']' || c == '}') {
      if (!open.empty()) open.pop_back();
      key = false;
    } else if (c == ',' && !open.empty()) {
      if (++open.back().separators >= kMaxTomlArrayItems) {
        throw JobError(fmt::format("{}:{}", source, line), "TOML",
                       fmt::format("an array or inline table holds more than {} items, the "
                                   "limit",
                                   kMaxTomlArrayItems));
      }
      key = open.back().bracket == '{';
      dots = 0;
    }
  }
}

}  // namespace noisefarm::detail
