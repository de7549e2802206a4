// Outcome of checking or decoding one received frame. Every value but kOk and kPending is a
// normal event on a bus (a status and a counter), never a reason to stop.
#pragma once

#include <cstdint>
#include <string_view>

namespace auv::protocol {

enum class RxStatus : std::uint8_t {
  kOk,
  kUnknownId,        ///< id not in the table (or, for decode<M>, not M's id)
  kWrongDlc,         ///< length differs from the table's DLC
  kBadCrc,           ///< E2E CRC mismatch: corrupted, masqueraded or another protocol version
  kRepeatedCounter,  ///< same counter as the last accepted frame of this id, or a copy
  kSkippedCounter,   ///< a seal's counter jumped beyond the window: held as resync evidence
  kOutOfRange,       ///< a raw value outside its signal's [min, max]
  kPending,          ///< held until the seal of its group vouches for it (not acted on yet)
  kBadSeal,          ///< a seal that matches no group of held frames
};

[[nodiscard]] constexpr std::string_view to_string(RxStatus status) {
  switch (status) {
    case RxStatus::kOk:
      return "ok";
    case RxStatus::kUnknownId:
      return "unknown id";
    case RxStatus::kWrongDlc:
      return "wrong dlc";
    case RxStatus::kBadCrc:
      return "bad crc";
    case RxStatus::kRepeatedCounter:
      return "repeated counter";
    case RxStatus::kSkippedCounter:
      return "skipped counter";
    case RxStatus::kOutOfRange:
      return "out of range";
    case RxStatus::kPending:
      return "pending";
    case RxStatus::kBadSeal:
      return "bad seal";
  }
  return "invalid status";
}

}  // namespace auv::protocol
