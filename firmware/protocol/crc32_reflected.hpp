// The table-driven register of a reflected 32-bit CRC, for any polynomial: CRC-32P4
// (crc32.hpp) and CRC-32 of IEEE 802.3 (crc32_ieee.hpp) differ only in it.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

namespace auv::protocol::crc32_detail {

/// The register after feeding the low kBits bits of each value, for every value.
template <std::uint32_t kReflectedPolynomial, std::size_t kEntries, int kBits>
constexpr std::array<std::uint32_t, kEntries> table() {
  std::array<std::uint32_t, kEntries> t{};
  for (std::size_t value = 0; value < t.size(); ++value) {
    auto crc = static_cast<std::uint32_t>(value);
    for (int bit = 0; bit < kBits; ++bit) {
      crc = (crc & 1u) != 0 ? (crc >> 1) ^ kReflectedPolynomial : crc >> 1;
    }
    t[value] = crc;
  }
  return t;
}

/// A byte at a time, 256 entries (1 KB).
template <std::uint32_t kReflectedPolynomial>
std::uint32_t update_bytewise(std::uint32_t state, std::span<const std::uint8_t> bytes) {
  static constexpr std::array<std::uint32_t, 256> kTable = table<kReflectedPolynomial, 256, 8>();
  for (const std::uint8_t byte : bytes) {
    state = (state >> 8) ^ kTable[(state ^ byte) & 0xFFu];
  }
  return state;
}

/// A nibble at a time, 16 entries (64 bytes): two lookups per byte.
template <std::uint32_t kReflectedPolynomial>
std::uint32_t update_nibblewise(std::uint32_t state, std::span<const std::uint8_t> bytes) {
  static constexpr std::array<std::uint32_t, 16> kTable = table<kReflectedPolynomial, 16, 4>();
  for (const std::uint8_t byte : bytes) {
    state ^= byte;
    state = (state >> 4) ^ kTable[state & 0x0Fu];
    state = (state >> 4) ^ kTable[state & 0x0Fu];
  }
  return state;
}

}  // namespace auv::protocol::crc32_detail
