// SPDX-License-Identifier: Apache-2.0
// Parsing of frame specifications, and chunks of them.
#include "noisefarm/frame_set.h"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <optional>
#include <stdexcept>

namespace noisefarm {
namespace {

std::string_view trim(std::string_view text) {
  while (!text.empty() && text.front() == ' ') text.remove_prefix(1);
  while (!text.empty() && text.back() == ' ') text.remove_suffix(1);
  return text;
}

// The whole of `text` as a decimal integer, or nothing.
std::optional<std::int64_t> integerOf(std::string_view text) {
  std::int64_t value = 0;
  auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || error != std::errc() || end != text.data() + text.size()) return {};
  return value;
}

std::int64_t parseNumber(std::string_view text, std::string_view part) {
  const std::optional<std::int64_t> number = integerOf(text);
  if (!number) {
    throw std::invalid_argument(fmt::format("'{}' is not a frame number or range", part));
  }
  const std::int64_t value = *number;
  if (value < -kMaxFrameNumber || value > kMaxFrameNumber) {
    throw std::invalid_argument(fmt::format("'{}': frame numbers lie in [-{}, {}]", part,
                                            kMaxFrameNumber, kMaxFrameNumber));
  }
  return value;
}

}  // namespace

ChunkSpec ChunkSpec::parse(std::string_view text) {
  const auto refuse = [&] {
    return std::invalid_argument(fmt::format(
        "'{}' is not a chunk: write I/N, the I-th of N chunks (1 <= I <= N <= {}), e.g. 3/8", text,
        kMaxFrames));
  };
  const std::string_view trimmed = trim(text);
  const std::size_t slash = trimmed.find('/');
  if (slash == std::string_view::npos) throw refuse();
  const std::optional<std::int64_t> index = integerOf(trimmed.substr(0, slash));
  const std::optional<std::int64_t> count = integerOf(trimmed.substr(slash + 1));
  if (!index || !count || *count > kMaxFrames || *index < 1 || *index > *count) throw refuse();
  return {*index, *count};
}

FrameSet FrameSet::chunk(std::int64_t index, std::int64_t count) const {
  if (count < 1 || index < 1 || index > count) {
    throw std::invalid_argument(fmt::format("chunk {}/{}: needs 1 <= I <= N", index, count));
  }
  // Chunk k holds frames [floor((k - 1) F / N), floor(k F / N)): contiguous, near-equal, and
  // chunk N ends exactly on frame F.
  const auto total = static_cast<std::int64_t>(frames_.size());
  const std::int64_t begin = (index - 1) * total / count, end = index * total / count;
  FrameSet part;
  part.frames_.assign(frames_.begin() + begin, frames_.begin() + end);
  part.spec_ = fmt::format("{} chunk {}/{}", spec_, index, count);
  return part;
}

FrameSet FrameSet::parse(std::string_view spec) {
  FrameSet set;
  set.spec_ = std::string(trim(spec));
  if (set.spec_.empty()) {
    throw std::invalid_argument(R"(empty frame spec (expected e.g. "7", "1-48", "1-48x2"))");
  }
  std::string_view rest = set.spec_;
  while (true) {
    std::size_t comma = rest.find(',');
    std::string_view part = trim(rest.substr(0, comma));
    // A range is A-B, or A..B as Blender writes it; a leading '-' belongs to a negative first
    // frame, not to the range.
    const std::size_t dots = part.find("..");
    const std::size_t dash = dots != std::string_view::npos ? dots : part.find('-', 1);
    const std::size_t separator = dots != std::string_view::npos ? 2 : 1;
    std::int64_t first = 0, last = 0, step = 1;
    if (dash == std::string_view::npos) {
      first = last = parseNumber(part, part);
    } else {
      first = parseNumber(trim(part.substr(0, dash)), part);
      std::string_view tail = part.substr(dash + separator);
      std::size_t step_at = tail.find_first_of("x:");
      last = parseNumber(trim(tail.substr(0, step_at)), part);
      if (step_at != std::string_view::npos) {
        step = parseNumber(trim(tail.substr(step_at + 1)), part);
        if (step <= 0)
          throw std::invalid_argument(fmt::format("'{}': the step must be >= 1", part));
      }
      if (last < first) {
        throw std::invalid_argument(
            fmt::format("'{}' runs backwards: write {}-{}", part, last, first));
      }
    }
    std::int64_t count = (last - first) / step + 1;
    if (count > kMaxFrames || static_cast<std::int64_t>(set.frames_.size()) + count > kMaxFrames) {
      throw std::invalid_argument(
          fmt::format("'{}' has more than {} frames; split the job", set.spec_, kMaxFrames));
    }
    for (std::int64_t frame = first; frame <= last; frame += step) set.frames_.push_back(frame);
    if (comma == std::string_view::npos) break;
    rest.remove_prefix(comma + 1);
  }
  std::sort(set.frames_.begin(), set.frames_.end());
  set.frames_.erase(std::unique(set.frames_.begin(), set.frames_.end()), set.frames_.end());
  return set;
}

}  // namespace noisefarm
