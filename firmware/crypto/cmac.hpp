// AES-128-CMAC (NIST SP 800-38B, RFC 4493): the tag the bus authentication truncates (issue
// 13 part 2), and a constant-time comparison of tags.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

#include "firmware/crypto/aes128.hpp"

namespace auv::crypto {

/// The full 128-bit CMAC of `message` (any length, 0 included) under `cipher`'s key
/// (RFC 4493 section 2.4). Callers truncate it to its leading bytes (SP 800-38B section 5.5).
[[nodiscard]] AesBlock aes_cmac(const Aes128& cipher, std::span<const std::uint8_t> message);

/// True when `a` and `b` hold the same bytes; the time depends on the length only.
[[nodiscard]] bool equal_constant_time(std::span<const std::uint8_t> a,
                                       std::span<const std::uint8_t> b);

}  // namespace auv::crypto
