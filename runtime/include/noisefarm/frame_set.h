// Frame specifications as farms and renderers write them: "7", "1-48", "1-48x2", "1-48:2" and
// comma lists of those.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace noisefarm {

// Refuse specs that expand to more frames than this: a typo such as "1-1000000000" would
// otherwise allocate gigabytes before any error could be reported.
inline constexpr std::int64_t kMaxFrames = 1'000'000;

class FrameSet {
 public:
  // Throws std::invalid_argument naming the offending part of `spec`.
  static FrameSet parse(std::string_view spec);

  const std::vector<std::int64_t>& frames() const { return frames_; }  // ascending, unique
  std::size_t size() const { return frames_.size(); }
  const std::string& spec() const { return spec_; }

 private:
  std::vector<std::int64_t> frames_;
  std::string spec_;
};

}  // namespace noisefarm
