// The bus key from a key file (issue 13 part 2: "provisioned from a key file for auv-fw and
// auv-sim, refused when missing, wrongly sized or readable by others").
//
// The file holds the 128-bit key as 32 hexadecimal digits, optionally followed by a space
// and the key's id (0-255 in decimal: the number of rotations it has seen; 0 when absent),
// optionally by one newline, nothing else. It is refused when it is not a regular file, when
// anyone but its owner may read or write it (mode & 077: `chmod 600`), when it holds
// anything else, and when it cannot be read. The key never appears in a message.
//
// A node's rotated key (hal/key_store.hpp) replaces its key file (KeyFileStore): written
// as digits, a space, the id and a newline, through PATH.tmp (mode 0600) renamed over PATH.
#pragma once

#include <array>
#include <cstdint>

#include "hal/key_store.hpp"
#include "hal/linux/file_replacer.hpp"

namespace auv::hal {

enum class KeyFileStatus : std::uint8_t {
  kOk = 0,
  kMissing,     ///< no such file
  kUnreadable,  ///< it exists but could not be opened or read
  kNotRegular,  ///< a directory, a device, a FIFO...
  kExposed,     ///< group or others have permissions on it
  kBadSize,     ///< not 32 digits (plus one optional newline)
  kBadDigit,    ///< a character that is not a hexadecimal digit
  kBadId,       ///< what follows the digits is not a space and an id of 0-255
};

struct KeyFileResult {
  KeyFileStatus status = KeyFileStatus::kUnreadable;
  std::array<std::uint8_t, 16> key{};  ///< zero unless kOk
  std::uint8_t id = 0;
};

[[nodiscard]] KeyFileResult load_key_file(const char* path);

/// What went wrong, for an operator: names the problem and the fix, never the key.
[[nodiscard]] const char* describe(KeyFileStatus status);

/// Writes `key` and `id` to `path` (mode 0600), replacing it atomically; false: not written
/// durably.
[[nodiscard]] bool save_key_file(const char* path, std::span<const std::uint8_t, kBusKeyBytes> key,
                                 std::uint8_t id);

/// A node's rotated key, kept in its key file (the one --key names).
class KeyFileStore final : public KeyStore {
 public:
  explicit KeyFileStore(const char* path) : file_(path) {}
  KeyStoreStatus store(std::span<const std::uint8_t, kBusKeyBytes> key, std::uint8_t id) override;

 private:
  FileReplacer file_;
};

}  // namespace auv::hal
