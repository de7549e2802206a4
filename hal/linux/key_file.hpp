// The bus key from a key file (issue 13 part 2: "provisioned from a key file for auv-fw and
// auv-sim, refused when missing, wrongly sized or readable by others").
//
// The file holds the 128-bit key as 32 hexadecimal digits, optionally followed by one
// newline, nothing else. It is refused when it is not a regular file, when anyone but its
// owner may read or write it (mode & 077: `chmod 600`), when it holds anything else, and
// when it cannot be read. The key never appears in a message.
#pragma once

#include <array>
#include <cstdint>

namespace auv::hal {

enum class KeyFileStatus : std::uint8_t {
  kOk = 0,
  kMissing,     ///< no such file
  kUnreadable,  ///< it exists but could not be opened or read
  kNotRegular,  ///< a directory, a device, a FIFO...
  kExposed,     ///< group or others have permissions on it
  kBadSize,     ///< not 32 digits (plus one optional newline)
  kBadDigit,    ///< a character that is not a hexadecimal digit
};

struct KeyFileResult {
  KeyFileStatus status = KeyFileStatus::kUnreadable;
  std::array<std::uint8_t, 16> key{};  ///< zero unless kOk
};

[[nodiscard]] KeyFileResult load_key_file(const char* path);

/// What went wrong, for an operator: names the problem and the fix, never the key.
[[nodiscard]] const char* describe(KeyFileStatus status);

}  // namespace auv::hal
