// CRC-8 SAE J1850 (polynomial 0x1D, MSB first, no reflection).
//
// Two parameter sets matter here:
//   sae_j1850()  init 0xFF, final xor 0xFF  -> check("123456789") = 0x4B (the catalogue value)
//   update(0, .) init 0x00, no final xor    -> check("123456789") = 0x37
// AUTOSAR E2E profile 1 chains Crc_CalculateCRC8 with start value 0xFF and "not first
// call" and xors the result with 0xFF; the xors cancel, so its CRC is the second set.
#pragma once

#include <cstdint>
#include <span>

namespace auv::protocol::crc8 {

inline constexpr std::uint8_t kPolynomial = 0x1D;
inline constexpr std::uint8_t kJ1850Init = 0xFF;
inline constexpr std::uint8_t kJ1850XorOut = 0xFF;

/// Feeds bytes into a running CRC register: no initial value, no final xor.
[[nodiscard]] std::uint8_t update(std::uint8_t state, std::span<const std::uint8_t> bytes);

/// CRC-8 SAE J1850 with its standard init and final xor.
[[nodiscard]] std::uint8_t sae_j1850(std::span<const std::uint8_t> bytes);

}  // namespace auv::protocol::crc8
