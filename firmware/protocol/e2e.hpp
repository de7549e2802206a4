// End-to-end protection of one frame, after AUTOSAR E2E profile 1 (variant 1A layout):
//   byte 0         CRC-8 SAE J1850 (profile-1 parameters, see crc8.hpp)
//   byte 1 [3:0]   4-bit rolling counter
//   data id        16 bits, not sent: 0x1000 * kProtocolVersion + CAN id; fed into the CRC
//                  low byte first, then high byte (profile 1 "DataIDMode BOTH")
// The CRC covers the data id and bytes 1..DLC-1, so a frame that arrives under another id,
// from a peer of another protocol version, or with a changed byte fails the check.
// Unlike profile 1 the counter uses all 16 values (15 wraps to 0), and it counts groups, not
// frames: every frame of a seal's group carries the group's counter (seal.hpp).
#pragma once

#include <cstdint>

#include "firmware/protocol/can_frame.hpp"
#include "firmware/protocol/table.hpp"

namespace auv::protocol::e2e {

inline constexpr std::uint8_t kCounterMask = 0x0F;
inline constexpr std::uint8_t kCounterModulo = 16;

/// The implicit 16-bit data id of a frame. Contract: can_id <= kMaxStandardId.
[[nodiscard]] constexpr std::uint16_t data_id(std::uint32_t can_id) {
  return static_cast<std::uint16_t>((std::uint32_t{kProtocolVersion} << 12) |
                                    (can_id & kMaxStandardId));
}

/// CRC the frame must carry in byte 0. Contract: 1 <= dlc <= 8, id <= kMaxStandardId.
[[nodiscard]] std::uint8_t compute_crc(const CanFrame& frame);

/// Writes the counter (mod 16) into byte 1 and then the CRC into byte 0 (AUTOSAR E2E_P01Protect).
/// Contract: 2 <= dlc <= 8, id <= kMaxStandardId.
void protect(CanFrame& frame, std::uint8_t counter);

[[nodiscard]] constexpr std::uint8_t counter_of(const CanFrame& frame) {
  return static_cast<std::uint8_t>(frame.data[1] & kCounterMask);
}

/// Steps from previous to current counter, 0..15 (1 is the only in-sequence value).
[[nodiscard]] constexpr std::uint8_t counter_delta(std::uint8_t previous, std::uint8_t current) {
  return static_cast<std::uint8_t>((current - previous) & kCounterMask);
}

}  // namespace auv::protocol::e2e
