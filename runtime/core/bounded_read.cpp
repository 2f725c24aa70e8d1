// SPDX-License-Identifier: Apache-2.0
// A read loop with a bound, retried on signals.
#include "core/bounded_read.h"

#include <unistd.h>

#include <cerrno>

namespace noisefarm::detail {

std::string readUpTo(int fd, std::size_t max_bytes) {
  std::string bytes(max_bytes, '\0');
  std::size_t length = 0;
  while (length < bytes.size()) {
    const ssize_t got = ::read(fd, bytes.data() + length, bytes.size() - length);
    if (got < 0 && errno == EINTR) continue;
    if (got <= 0) break;
    length += static_cast<std::size_t>(got);
  }
  bytes.resize(length);
  return bytes;
}

}  // namespace noisefarm::detail
