// CRC-8 SAE J1850: byte-wise with a 256-entry table built at compile time (lives in flash).
#include "firmware/protocol/crc8.hpp"

#include <array>
#include <cstddef>

namespace auv::protocol::crc8 {
namespace {

constexpr std::array<std::uint8_t, 256> make_table() {
  std::array<std::uint8_t, 256> table{};
  for (std::size_t byte = 0; byte < table.size(); ++byte) {
    auto crc = static_cast<std::uint8_t>(byte);
    for (int bit = 0; bit < 8; ++bit) {
      const bool msb = (crc & 0x80u) != 0;
      crc = static_cast<std::uint8_t>(crc << 1);
      if (msb) {
        crc = static_cast<std::uint8_t>(crc ^ kPolynomial);
      }
    }
    table[byte] = crc;
  }
  return table;
}

constexpr std::array<std::uint8_t, 256> kTable = make_table();

}  // namespace

std::uint8_t update(std::uint8_t state, std::span<const std::uint8_t> bytes) {
  for (const std::uint8_t byte : bytes) {
    state = kTable[static_cast<std::uint8_t>(state ^ byte)];
  }
  return state;
}

std::uint8_t sae_j1850(std::span<const std::uint8_t> bytes) {
  return static_cast<std::uint8_t>(update(kJ1850Init, bytes) ^ kJ1850XorOut);
}

}  // namespace auv::protocol::crc8
