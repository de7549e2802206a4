// Where a node keeps its bus key across a reboot once it has been rotated (issue 13 part 2:
// "key rotation sends the new key wrapped under the old one"; docs/security.md, "Keys").
// The first key is provisioned from outside (a key file on Linux, a flash page on bare
// metal); a rotation stores the new key and its id here before the node uses it, so that a
// power cut leaves the old key or the new one, never a node without a key.
//
// Back ends: hal/linux (the key file, replaced atomically), hal/loopback (RAM: tests and the
// in-process bench).
#pragma once

#include <cstdint>
#include <span>

namespace auv::hal {

inline constexpr std::size_t kBusKeyBytes = 16;

enum class [[nodiscard]] KeyStoreStatus : std::uint8_t{
    kOk = 0,
    kIoError,  ///< not stored (the old key stays the one that survives a reboot)
};

class KeyStore {
 public:
  /// Stores `key` as the bus key with id `id`; kOk only once it would survive a power cut.
  virtual KeyStoreStatus store(std::span<const std::uint8_t, kBusKeyBytes> key,
                               std::uint8_t id) = 0;

 protected:
  KeyStore() = default;
  KeyStore(const KeyStore&) = default;
  KeyStore& operator=(const KeyStore&) = default;
  ~KeyStore() = default;
};

}  // namespace auv::hal
