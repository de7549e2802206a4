// CRC-32 of IEEE 802.3 (ISO-HDLC, zlib's crc32: polynomial 0x04C11DB7, reflected in and
// out, init 0xFFFFFFFF, final xor 0xFFFFFFFF): check("123456789") = 0xCBF43926. It
// protects a mission over ISO-TP (docs/protocol.md, "Missions"), where any tool can
// compute it (Python's zlib.crc32, binascii). A nibble table (64 bytes): a mission is
// checked once per upload.
#pragma once

#include <cstdint>
#include <span>

namespace auv::protocol::crc32_ieee {

inline constexpr std::uint32_t kReflectedPolynomial = 0xEDB88320u;
inline constexpr std::uint32_t kInit = 0xFFFFFFFFu;
inline constexpr std::uint32_t kXorOut = 0xFFFFFFFFu;

/// Feeds bytes into a running register (start from kInit).
[[nodiscard]] std::uint32_t update(std::uint32_t state, std::span<const std::uint8_t> bytes);

[[nodiscard]] constexpr std::uint32_t finish(std::uint32_t state) {
  return state ^ kXorOut;
}

/// CRC-32 (IEEE) of bytes.
[[nodiscard]] std::uint32_t of(std::span<const std::uint8_t> bytes);

}  // namespace auv::protocol::crc32_ieee
