// Outcome of checking or decoding one received frame. Every value but Ok is a normal event
// on a bus (a status and a counter), never a reason to stop.
#pragma once

#include <cstdint>
#include <string_view>

namespace auv::protocol {

enum class RxStatus : std::uint8_t {
  Ok,
  UnknownId,        ///< id not in the table (or, for decode<M>, not M's id)
  WrongDlc,         ///< length differs from the table's DLC
  BadCrc,           ///< E2E CRC mismatch: corrupted, masqueraded or another protocol version
  RepeatedCounter,  ///< same counter as the last accepted frame of this id
  SkippedCounter,   ///< counter jumped by more than one: frames were lost
  OutOfRange,       ///< a raw value outside its signal's [min, max]
};

[[nodiscard]] constexpr std::string_view to_string(RxStatus status) {
  switch (status) {
    case RxStatus::Ok:
      return "ok";
    case RxStatus::UnknownId:
      return "unknown id";
    case RxStatus::WrongDlc:
      return "wrong dlc";
    case RxStatus::BadCrc:
      return "bad crc";
    case RxStatus::RepeatedCounter:
      return "repeated counter";
    case RxStatus::SkippedCounter:
      return "skipped counter";
    case RxStatus::OutOfRange:
      return "out of range";
  }
  return "invalid status";
}

}  // namespace auv::protocol
