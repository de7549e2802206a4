// One classic CAN 2.0A data frame as the protocol, the HAL and the simulator exchange it.
#pragma once

#include <array>
#include <cstdint>

namespace auv::protocol {

/// Largest standard (11-bit) identifier; anything above is not a frame of this protocol.
inline constexpr std::uint32_t kMaxStandardId = 0x7FF;
/// Classic CAN carries at most 8 data bytes.
inline constexpr std::uint8_t kMaxDlc = 8;

struct CanFrame {
  std::uint32_t id = 0;  ///< 11-bit identifier (values above kMaxStandardId are foreign)
  std::uint8_t dlc = 0;  ///< number of valid bytes in data, 0..8
  std::array<std::uint8_t, kMaxDlc> data{};  ///< bytes at and beyond dlc carry no meaning
};

}  // namespace auv::protocol
