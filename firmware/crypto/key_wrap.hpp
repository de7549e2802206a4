// AES key wrap (RFC 3394, NIST SP 800-38F "KW"): how a new bus key travels under the old one
// (issue 13 part 2, key rotation). Keys of 2 to kMaxKeyWrapBlocks 64-bit blocks (128 to 256
// bits), the default initial value A6A6A6A6A6A6A6A6, no heap.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

#include "firmware/crypto/aes128.hpp"

namespace auv::crypto {

inline constexpr std::size_t kKeyWrapBlockBytes = 8;
inline constexpr std::size_t kMaxKeyWrapBlocks = 4;

enum class KeyWrapStatus : std::uint8_t {
  kOk = 0,
  kBadLength,  ///< the key is not 2..4 whole 64-bit blocks, or `out` is not 8 bytes longer
  kIntegrity,  ///< unwrap: the initial value did not come back (wrong KEK or a changed frame)
};

/// Wraps `key` (16, 24 or 32 bytes) under `kek` into `out` (key.size() + 8 bytes),
/// RFC 3394 section 2.2.1.
[[nodiscard]] KeyWrapStatus aes_key_wrap(const Aes128& kek, std::span<const std::uint8_t> key,
                                         std::span<std::uint8_t> out);

/// Unwraps `wrapped` (24, 32 or 40 bytes) into `key` (wrapped.size() - 8 bytes), RFC 3394
/// section 2.2.2, checking the initial value in constant time. On kIntegrity `key` is
/// zeroed: nothing of a failed unwrap is left to use.
[[nodiscard]] KeyWrapStatus aes_key_unwrap(const Aes128& kek, std::span<const std::uint8_t> wrapped,
                                           std::span<std::uint8_t> key);

}  // namespace auv::crypto
