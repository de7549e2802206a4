// Outcome of checking or decoding one received frame. Every value but kOk is a normal event
// on a bus (a status and a counter), never a reason to stop.
#pragma once

#include <cstdint>
#include <string_view>

namespace auv::protocol {

enum class RxStatus : std::uint8_t {
  kOk,
  kUnknownId,        ///< id not in the table (or, for decode<M>, not M's id)
  kWrongDlc,         ///< length differs from the table's DLC
  kBadCrc,           ///< E2E CRC mismatch: corrupted, masqueraded or another protocol version
  kRepeatedCounter,  ///< same counter as the last accepted frame of this id
  kSkippedCounter,   ///< counter jumped by more than one: frames were lost
  kOutOfRange,       ///< a raw value outside its signal's [min, max]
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
  }
  return "invalid status";
}

}  // namespace auv::protocol
