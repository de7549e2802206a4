// Untyped codec: physical values <-> raw bits of one signal, and value arrays <-> frames of
// one table message. The typed API in codec.hpp is built on it; tools that walk the table
// (DBC writer, fuzzer) use it directly.
#pragma once

#include <array>
#include <cstdint>
#include <span>

#include "firmware/protocol/can_frame.hpp"
#include "firmware/protocol/spec.hpp"
#include "firmware/protocol/status.hpp"

namespace auv::protocol {

/// One physical value per payload signal, in table order. Values are carried as double so
/// that 32-bit integers and 24-bit fixed-point values scale without rounding loss.
using SignalValues = std::array<double, kMaxSignals>;

struct RawValue {
  std::uint64_t bits = 0;  ///< the field as it goes on the wire (two's complement if signed)
  bool saturated = false;  ///< the value was outside [min, max] (or NaN) and was limited
};

/// Nearest raw value to physical within the signal's [min, max]. Out of range saturates to
/// the nearer limit; NaN becomes the raw value nearest to 0. Both report saturated.
[[nodiscard]] RawValue to_raw(const Signal& signal, double physical);

/// physical = raw * factor + offset (Float32: the float itself).
[[nodiscard]] double to_physical(const Signal& signal, std::uint64_t bits);

/// The field holds a value in [min, max] (Float32: finite and in [min, max]).
[[nodiscard]] bool in_range(const Signal& signal, std::uint64_t bits);

struct [[nodiscard]] Encoded {
  CanFrame frame{};
  std::uint16_t saturated_mask = 0;  ///< bit i: payload signal i was limited
  [[nodiscard]] bool saturated() const { return saturated_mask != 0; }
};

/// Frame of message with the given values and E2E counter. Contract: values.size() equals
/// message.signals.size().
[[nodiscard]] Encoded pack(const Message& message, std::span<const double> values,
                           std::uint8_t counter);

/// Payload values of a frame of message, in table order. Contract: the frame passed
/// check_integrity for this message; values.size() >= message.signals.size().
void unpack(const Message& message, const CanFrame& frame, std::span<double> values);

struct Integrity {
  RxStatus status = RxStatus::kUnknownId;
  const Message* message = nullptr;  ///< the table entry when the id is known
};

/// Stateless checks in order: known 11-bit id, DLC as in the table, CRC.
[[nodiscard]] Integrity check_integrity(const CanFrame& frame);

/// Every payload signal within [min, max]. Contract: frame.dlc == message.dlc.
[[nodiscard]] RxStatus check_ranges(const Message& message, const CanFrame& frame);

/// check_integrity, then check_ranges: everything but the counter sequence.
[[nodiscard]] RxStatus verify(const CanFrame& frame);

}  // namespace auv::protocol
