// Little-endian 32-bit fields in byte buffers (the mission transfer's trailer, the flash
// freshness log's records). Contract: at + 4 <= bytes.size().
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

namespace auv::protocol {

constexpr void store_le32(std::span<std::uint8_t> bytes, std::size_t at, std::uint32_t v) {
  for (std::size_t i = 0; i < 4; ++i) {
    bytes[at + i] = static_cast<std::uint8_t>(v >> (8 * i));
  }
}

[[nodiscard]] constexpr std::uint32_t load_le32(std::span<const std::uint8_t> bytes,
                                                std::size_t at) {
  std::uint32_t v = 0;
  for (std::size_t i = 0; i < 4; ++i) {
    v |= static_cast<std::uint32_t>(bytes[at + i]) << (8 * i);
  }
  return v;
}

}  // namespace auv::protocol
