// Bus time of the message set: classic CAN base-format frame lengths, nominal and with the
// worst case of bit stuffing (Davis, Burns, Bril, Lukkien 2007: stuffing applies to the
// 34 + 8n bits from SOF to the CRC and adds at most floor((34 + 8n - 1) / 4) bits).
#pragma once

#include <cstdint>

#include "firmware/protocol/table.hpp"

namespace auv::protocol::bus_load {

/// SOF, id, RTR, IDE, r0, DLC and CRC: the stuffed part of a frame without its data.
inline constexpr std::uint32_t kStuffedOverheadBits = 34;
/// CRC delimiter, ACK slot and delimiter, EOF, intermission: never stuffed.
inline constexpr std::uint32_t kUnstuffedTailBits = 13;

[[nodiscard]] constexpr std::uint32_t nominal_frame_bits(std::uint8_t dlc) {
  return kStuffedOverheadBits + 8u * dlc + kUnstuffedTailBits;
}

[[nodiscard]] constexpr std::uint32_t worst_case_frame_bits(std::uint8_t dlc) {
  const std::uint32_t stuffed = kStuffedOverheadBits + 8u * dlc;
  return stuffed + kUnstuffedTailBits + (stuffed - 1u) / 4u;
}

/// Bits per second of all periodic messages, worst-case stuffing (event messages excluded).
[[nodiscard]] constexpr std::uint32_t periodic_worst_case_bits_per_s() {
  std::uint32_t bits_per_s = 0;
  for (const Message& m : kMessages) {
    if (m.period_ms > 0) {
      bits_per_s += worst_case_frame_bits(m.dlc) * 1000u / m.period_ms;
    }
  }
  return bits_per_s;
}

/// Same, nominal (no stuff bits).
[[nodiscard]] constexpr std::uint32_t periodic_nominal_bits_per_s() {
  std::uint32_t bits_per_s = 0;
  for (const Message& m : kMessages) {
    if (m.period_ms > 0) {
      bits_per_s += nominal_frame_bits(m.dlc) * 1000u / m.period_ms;
    }
  }
  return bits_per_s;
}

}  // namespace auv::protocol::bus_load
