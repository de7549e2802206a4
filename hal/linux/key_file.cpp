// The bus key from a key file.
#include "hal/linux/key_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>

#include "hal/linux/read_up_to.hpp"

namespace auv::hal {

namespace {

constexpr std::size_t kDigits = 32;
constexpr std::size_t kLongestFile = kDigits + 1 + 3 + 1;  // digits, " 255", newline

/// The id after the digits: "" (0), or " " and 1-3 decimal digits up to 255; then an
/// optional newline. -1: anything else.
int parse_id(const char* rest, std::size_t size) {
  if (size > 0 && rest[size - 1] == '\n') {
    --size;
  }
  if (size == 0) {
    return 0;
  }
  if (rest[0] != ' ' || size < 2 || size > 4) {
    return -1;
  }
  int id = 0;
  for (std::size_t i = 1; i < size; ++i) {
    if (rest[i] < '0' || rest[i] > '9') {
      return -1;
    }
    id = id * 10 + (rest[i] - '0');
  }
  return id <= 255 ? id : -1;
}

/// 0-15, or -1 for a character that is not a hexadecimal digit.
int digit_value(char c) {
  if (c >= '0' && c <= '9') {
    return c - '0';
  }
  if (c >= 'a' && c <= 'f') {
    return c - 'a' + 10;
  }
  if (c >= 'A' && c <= 'F') {
    return c - 'A' + 10;
  }
  return -1;
}

/// Overwrites a buffer that held key material (not optimised away: volatile stores).
template <std::size_t N>
void wipe(std::array<char, N>& buffer) {
  volatile char* p = buffer.data();
  for (std::size_t i = 0; i < N; ++i) {
    p[i] = 0;
  }
}

}  // namespace

KeyFileResult load_key_file(const char* path) {
  KeyFileResult result;
  // O_NONBLOCK: no FIFO can make the open wait; fstat on the open file, so that what is
  // checked is what is read.
  const int fd = ::open(path, O_RDONLY | O_CLOEXEC | O_NONBLOCK);
  if (fd < 0) {
    result.status = errno == ENOENT ? KeyFileStatus::kMissing : KeyFileStatus::kUnreadable;
    return result;
  }
  struct stat info {};
  if (::fstat(fd, &info) != 0) {
    ::close(fd);
    result.status = KeyFileStatus::kUnreadable;
    return result;
  }
  if (!S_ISREG(info.st_mode)) {
    ::close(fd);
    result.status = KeyFileStatus::kNotRegular;
    return result;
  }
  if ((info.st_mode & 077) != 0) {
    ::close(fd);
    result.status = KeyFileStatus::kExposed;
    return result;
  }
  std::array<char, kLongestFile + 1> text{};  // one more than the longest valid file
  const long read = read_up_to(fd, text.data(), text.size());
  if (read < 0) {
    ::close(fd);
    wipe(text);
    result.status = KeyFileStatus::kUnreadable;
    return result;
  }
  const auto size = static_cast<std::size_t>(read);
  ::close(fd);
  if (size < kDigits || size > kLongestFile) {
    wipe(text);
    result.status = KeyFileStatus::kBadSize;
    return result;
  }
  const int id = parse_id(text.data() + kDigits, size - kDigits);
  if (id < 0) {
    // A space and something after it is a bad id; anything else after the digits, a size.
    result.status = text[kDigits] == ' ' && size > kDigits + 1 ? KeyFileStatus::kBadId
                                                               : KeyFileStatus::kBadSize;
    wipe(text);
    return result;
  }
  result.id = static_cast<std::uint8_t>(id);
  for (std::size_t i = 0; i < kDigits; i += 2) {
    const int high = digit_value(text[i]);
    const int low = digit_value(text[i + 1]);
    if (high < 0 || low < 0) {
      wipe(text);
      result.key = {};
      result.status = KeyFileStatus::kBadDigit;
      return result;
    }
    result.key[i / 2] = static_cast<std::uint8_t>(high * 16 + low);
  }
  wipe(text);
  result.status = KeyFileStatus::kOk;
  return result;
}

const char* describe(KeyFileStatus status) {
  switch (status) {
    case KeyFileStatus::kOk:
      return "key loaded";
    case KeyFileStatus::kMissing:
      return "the key file does not exist";
    case KeyFileStatus::kUnreadable:
      return "the key file could not be opened or read (permissions?)";
    case KeyFileStatus::kNotRegular:
      return "the key file is not a regular file";
    case KeyFileStatus::kExposed:
      return "the key file may be read or written by group or others (chmod 600 it)";
    case KeyFileStatus::kBadSize:
      return "the key file must hold exactly 32 hexadecimal digits (128 bits), optionally a "
             "space and the key id (0-255), one optional newline, nothing else";
    case KeyFileStatus::kBadId:
      return "the key id after the 32 digits must be a space and a number of 0-255";
    case KeyFileStatus::kBadDigit:
      return "the key file holds a character that is not a hexadecimal digit";
  }
  return "unknown key file status";
}

bool save_key_file(const char* path, std::span<const std::uint8_t, kBusKeyBytes> key,
                   std::uint8_t id) {
  return KeyFileStore(path).store(key, id) == KeyStoreStatus::kOk;
}

KeyStoreStatus KeyFileStore::store(std::span<const std::uint8_t, kBusKeyBytes> key,
                                   std::uint8_t id) {
  constexpr std::array<char, 16> kHex{'0', '1', '2', '3', '4', '5', '6', '7',
                                      '8', '9', 'a', 'b', 'c', 'd', 'e', 'f'};
  std::array<char, kLongestFile> text{};
  std::size_t n = 0;
  for (const std::uint8_t b : key) {
    text[n++] = kHex[b >> 4];
    text[n++] = kHex[b & 0x0F];
  }
  text[n++] = ' ';
  if (id >= 100) {
    text[n++] = static_cast<char>('0' + id / 100);
  }
  if (id >= 10) {
    text[n++] = static_cast<char>('0' + (id / 10) % 10);
  }
  text[n++] = static_cast<char>('0' + id % 10);
  text[n++] = '\n';
  const FileReplacer::Result replaced =
      file_.replace(reinterpret_cast<const std::uint8_t*>(text.data()), n);
  wipe(text);
  // Renamed but the folder's fsync failed: the file holds the new key, which the next start
  // reads; only a power cut might bring the old one back, and the operator keeps both key
  // files. Said stored, so that the node uses the key its key file holds.
  return replaced == FileReplacer::Result::kFailed ? KeyStoreStatus::kIoError : KeyStoreStatus::kOk;
}

}  // namespace auv::hal
