// SPDX-License-Identifier: Apache-2.0
// Host float arrays of rendered frames: heap memory or blocks given by a device.
#include "noisefarm/frame_buffer.h"

#include <utility>

namespace noisefarm {

HostFloats& HostFloats::operator=(const HostFloats& other) {
  if (this == &other) return *this;
  HostFloats copy;
  copy.resize(other.size_);
  std::copy(other.begin(), other.end(), copy.begin());
  return *this = std::move(copy);
}

HostFloats& HostFloats::operator=(HostFloats&& other) noexcept {
  if (this == &other) return *this;
  data_ = std::exchange(other.data_, nullptr);
  size_ = std::exchange(other.size_, 0);
  capacity_ = std::exchange(other.capacity_, 0);
  keeper_ = std::move(other.keeper_);
  other.keeper_.reset();
  owner_ = std::exchange(other.owner_, nullptr);
  return *this;
}

void HostFloats::resize(std::size_t count) {
  if (count <= capacity_) {
    std::fill(data_ + std::min(size_, count), data_ + count, 0.0f);
    size_ = count;
    return;
  }
  std::shared_ptr<float[]> heap(new float[count]());
  std::copy(begin(), end(), heap.get());
  *this = HostFloats(heap.get(), count, heap, nullptr);
}

void HostFloats::assign(std::size_t count, float value) {
  resize(count);
  std::fill(begin(), end(), value);
}

}  // namespace noisefarm
