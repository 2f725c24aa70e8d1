// SPDX-License-Identifier: Apache-2.0
// Frame specifications as farms and renderers write them: "7", "1-48", "1-48x2", "1-48:2" and
// comma lists of those; and the chunks a farm splits them into.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace noisefarm {

// Refuse specs that expand to more frames than this: a typo such as "1-1000000000" would
// otherwise allocate gigabytes before any error could be reported.
inline constexpr std::int64_t kMaxFrames = 1'000'000;
// Frame numbers lie in [-kMaxFrameNumber, kMaxFrameNumber]: nine digits and a sign.
inline constexpr std::int64_t kMaxFrameNumber = 999'999'999;

// A chunk "I/N" of a farm's job: the I-th (1-based) of N.
struct ChunkSpec {
  std::int64_t index = 1;
  std::int64_t count = 1;
  // Throws std::invalid_argument saying what "I/N" must be.
  static ChunkSpec parse(std::string_view text);
};

class FrameSet {
 public:
  // Throws std::invalid_argument naming the offending part of `spec`.
  static FrameSet parse(std::string_view spec);

  // The `index`-th (1-based) of `count` contiguous chunks of the frames, sizes differing by
  // at most one, the last ending on the last frame; empty when there are fewer frames than
  // chunks. Throws std::invalid_argument unless 1 <= index <= count.
  FrameSet chunk(std::int64_t index, std::int64_t count) const;

  const std::vector<std::int64_t>& frames() const { return frames_; }  // ascending, unique
  std::size_t size() const { return frames_.size(); }
  bool empty() const { return frames_.empty(); }
  const std::string& spec() const { return spec_; }

 private:
  std::vector<std::int64_t> frames_;
  std::string spec_;
};

}  // namespace noisefarm
