// CRC-32 (IEEE) a nibble at a time.
#include "firmware/protocol/crc32_ieee.hpp"

#include <array>
#include <cstddef>

namespace auv::protocol::crc32_ieee {
namespace {

constexpr std::array<std::uint32_t, 16> make_table() {
  std::array<std::uint32_t, 16> table{};
  for (std::size_t value = 0; value < table.size(); ++value) {
    auto crc = static_cast<std::uint32_t>(value);
    for (int bit = 0; bit < 4; ++bit) {
      crc = (crc & 1u) != 0 ? (crc >> 1) ^ kReflectedPolynomial : crc >> 1;
    }
    table[value] = crc;
  }
  return table;
}

}  // namespace

std::uint32_t update(std::uint32_t state, std::span<const std::uint8_t> bytes) {
  static constexpr std::array<std::uint32_t, 16> kTable = make_table();
  for (const std::uint8_t byte : bytes) {
    state ^= byte;
    state = (state >> 4) ^ kTable[state & 0x0Fu];
    state = (state >> 4) ^ kTable[state & 0x0Fu];
  }
  return state;
}

std::uint32_t of(std::span<const std::uint8_t> bytes) {
  return finish(update(kInit, bytes));
}

}  // namespace auv::protocol::crc32_ieee
