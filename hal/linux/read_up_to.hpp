// Reads a small file's bytes: up to `capacity` bytes from `fd` into `buffer`, through short
// reads and EINTR, stopping at the end of the file or when the buffer is full. The number
// of bytes read, or -1 on a read error. Callers size the buffer one byte past the longest
// valid content, so that a longer file shows as one.
#pragma once

#include <unistd.h>

#include <cerrno>
#include <cstddef>

namespace auv::hal {

inline long read_up_to(int fd, void* buffer, std::size_t capacity) {
  auto* bytes = static_cast<unsigned char*>(buffer);
  std::size_t size = 0;
  while (size < capacity) {
    const ssize_t n = ::read(fd, bytes + size, capacity - size);
    if (n < 0 && errno == EINTR) {
      continue;
    }
    if (n < 0) {
      return -1;
    }
    if (n == 0) {
      break;
    }
    size += static_cast<std::size_t>(n);
  }
  return static_cast<long>(size);
}

}  // namespace auv::hal
