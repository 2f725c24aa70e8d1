// SPDX-License-Identifier: Apache-2.0
// A rendered frame in host memory: linear-light RGBA floats, rows `pitch` pixels apart.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <memory>

namespace noisefarm {

// Limits that keep a frame, or an image read, from exhausting memory before any error can be
// reported.
inline constexpr std::int64_t kMaxDimension = 65536;
inline constexpr std::int64_t kMaxPixels = std::int64_t{1} << 28;  // 268 Mpixels: 4 GiB RGBA
// What --max-pixels may raise the limit to: kernels index a frame's pixels with 32-bit ints,
// and a padded frame of 2^30 pixels stays below 2^31.
inline constexpr std::int64_t kLargestMaxPixels = std::int64_t{1} << 30;

// Floats in host memory. The memory is either the array's own (heap) or a block it was given,
// with whatever keeps that block alive: a renderer gives frames mapped, pinned device buffers,
// so read-back is a DMA transfer (or no copy at all where the device shares host memory).
// Copies are always heap memory.
class HostFloats {
 public:
  HostFloats() = default;
  explicit HostFloats(std::size_t count, float value = 0.0f) { assign(count, value); }
  // `count` floats at `data`, valid while `keeper` lives; `owner` tells whose block it is.
  HostFloats(float* data, std::size_t count, std::shared_ptr<void> keeper, const void* owner)
      : data_(data), size_(count), capacity_(count), keeper_(std::move(keeper)), owner_(owner) {}
  HostFloats(const HostFloats& other) { *this = other; }
  HostFloats& operator=(const HostFloats& other);
  HostFloats(HostFloats&& other) noexcept { *this = std::move(other); }
  HostFloats& operator=(HostFloats&& other) noexcept;

  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  float* data() { return data_; }
  const float* data() const { return data_; }
  float* begin() { return data_; }
  float* end() { return data_ + size_; }
  const float* begin() const { return data_; }
  const float* end() const { return data_ + size_; }
  float& operator[](std::size_t i) { return data_[i]; }
  const float& operator[](std::size_t i) const { return data_[i]; }

  // Keeps the first min(size, count) floats; new ones are zero. Within the capacity the memory
  // stays where it is (a given block stays given), beyond it moves to the heap.
  void resize(std::size_t count);
  void assign(std::size_t count, float value);

  // The `owner` of a given block (null for heap memory) and what keeps the block alive.
  const void* owner() const { return owner_; }
  const std::shared_ptr<void>& keeper() const { return keeper_; }

  friend bool operator==(const HostFloats& a, const HostFloats& b) {
    return std::equal(a.begin(), a.end(), b.begin(), b.end());
  }

 private:
  float* data_ = nullptr;
  std::size_t size_ = 0;
  std::size_t capacity_ = 0;
  std::shared_ptr<void> keeper_;
  const void* owner_ = nullptr;
};

struct FrameBuffer {
 public:
  int width = 0;
  int height = 0;
  int pitch = 0;  // pixels from one row to the next (>= width: device rows are padded)
  HostFloats rgba;
  // The noise-space gradient of the pattern, 4 floats a pixel laid out as `rgba`; empty unless
  // the job writes derivative channels.
  HostFloats gradients;
  // The pattern's value at each pixel, one float a pixel laid out as `rgba`; empty unless the
  // renderer was asked for them.
  HostFloats values;

  const float* pixel(int x, int y) const { return rgba.data() + offset(x, y); }
  const float* gradient(int x, int y) const { return gradients.data() + offset(x, y); }
  float value(int x, int y) const { return values[offset(x, y) / 4]; }

 private:
  std::size_t offset(int x, int y) const { return (static_cast<std::size_t>(y) * pitch + x) * 4; }
};

}  // namespace noisefarm
