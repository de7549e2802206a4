// CRC-32P4 a nibble at a time: a 16-entry table (64 bytes of flash) built at compile time,
// two lookups per byte. A 256-entry table would halve the lookups for 1 KB of flash; the
// digests cover a few dozen bytes per tick, so the small table is the better trade.
#include "firmware/protocol/crc32.hpp"

#include <array>
#include <cstddef>

namespace auv::protocol::crc32 {
namespace {

constexpr std::array<std::uint32_t, 16> make_table() {
  std::array<std::uint32_t, 16> table{};
  for (std::size_t nibble = 0; nibble < table.size(); ++nibble) {
    auto crc = static_cast<std::uint32_t>(nibble);
    for (int bit = 0; bit < 4; ++bit) {
      crc = (crc & 1u) != 0 ? (crc >> 1) ^ kReflectedPolynomial : crc >> 1;
    }
    table[nibble] = crc;
  }
  return table;
}

constexpr std::array<std::uint32_t, 16> kTable = make_table();

}  // namespace

std::uint32_t update(std::uint32_t state, std::span<const std::uint8_t> bytes) {
  for (const std::uint8_t byte : bytes) {
    state ^= byte;
    state = (state >> 4) ^ kTable[state & 0x0Fu];
    state = (state >> 4) ^ kTable[state & 0x0Fu];
  }
  return state;
}

std::uint32_t p4(std::span<const std::uint8_t> bytes) {
  return finish(update(kInit, bytes));
}

}  // namespace auv::protocol::crc32
