// Replaces a small file atomically and durably.
#include "hal/linux/file_replacer.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>  // rename
#include <cstring>

namespace auv::hal {

namespace {

bool write_all(int fd, const std::uint8_t* data, std::size_t size) {
  while (size > 0) {
    const ssize_t n = ::write(fd, data, size);
    if (n < 0 && errno == EINTR) {
      continue;
    }
    if (n <= 0) {
      return false;
    }
    data += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

}  // namespace

FileReplacer::FileReplacer(const char* path) {
  const std::size_t n = path == nullptr ? 0 : std::strlen(path);
  if (n == 0 || n + 5 > kMaxPathBytes) {  // room for ".tmp" and the NUL
    return;
  }
  std::memcpy(path_.data(), path, n);
  std::memcpy(temporary_.data(), path, n);
  std::memcpy(temporary_.data() + n, ".tmp", 5);
  const char* slash = std::strrchr(path, '/');
  if (slash == nullptr) {
    directory_[0] = '.';
  } else if (slash == path) {
    directory_[0] = '/';
  } else {
    std::memcpy(directory_.data(), path, static_cast<std::size_t>(slash - path));
  }
  usable_ = true;
}

FileReplacer::Result FileReplacer::replace(const std::uint8_t* data, std::size_t size) const {
  if (!usable_) {
    return Result::kFailed;
  }
  // A new file of our own: never one planted at PATH.tmp (a link, or a file another user
  // may read) that would then receive a key.
  (void)::unlink(temporary_.data());
  const int fd =
      ::open(temporary_.data(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0600);
  if (fd < 0) {
    return Result::kFailed;
  }
  const bool written = write_all(fd, data, size) && ::fsync(fd) == 0;
  if (::close(fd) != 0 || !written || ::rename(temporary_.data(), path_.data()) != 0) {
    (void)::unlink(temporary_.data());
    return Result::kFailed;
  }
  // The rename made durable: without it a power cut could bring the old file back.
  const int dir = ::open(directory_.data(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dir < 0) {
    return Result::kReplaced;
  }
  const bool synced = ::fsync(dir) == 0;
  ::close(dir);
  return synced ? Result::kDurable : Result::kReplaced;
}

}  // namespace auv::hal
