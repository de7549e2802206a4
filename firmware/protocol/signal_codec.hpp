// Untyped codec: a value <-> the raw bits of one signal, and raw bits <-> frames of one
// table message, in integers only (issue 12: no double arithmetic in a node image; a float
// is scaled by integer_scaling.hpp with the signal's integer scale). The typed API in
// codec.hpp is built on it; tools that walk the table (DBC writer, fuzzer) use it directly.
#pragma once

#include <array>
#include <cstdint>
#include <span>

#include "firmware/protocol/can_frame.hpp"
#include "firmware/protocol/layout.hpp"
#include "firmware/protocol/spec.hpp"
#include "firmware/protocol/status.hpp"

namespace auv::protocol {

/// The fields of one message as they go on the wire, one per payload signal in table order.
using RawFields = std::array<std::uint64_t, kMaxSignals>;

struct RawValue {
  std::uint64_t bits = 0;  ///< the field as it goes on the wire (two's complement if signed)
  bool saturated = false;  ///< the value was outside [min, max] (or NaN) and was limited
};

/// The raw step nearest to physical within the signal's [min, max] (ties away from zero in
/// steps); Float32: the float itself. A value whose nearest step is out of range saturates
/// to the nearer limit; NaN becomes the raw value nearest to 0. Both report saturated. (The
/// double codec before session 16 also flagged a value exactly half a step beyond a limit
/// that rounds onto it; only an unsigned limit of 1 or more could show the difference.)
[[nodiscard]] RawValue float_to_raw(const SignalLayout& signal, float physical);

/// An integer value of an unscaled unsigned signal (factor 1, offset 0: codec.hpp's
/// integer, enum and bool fields), limited to [min, max] and reported when it was not in.
[[nodiscard]] RawValue integer_to_raw(const SignalLayout& signal, std::int64_t value);

/// The nearest float to raw * factor + offset (Float32: the float itself).
[[nodiscard]] float raw_to_float(const SignalLayout& signal, std::uint64_t bits);

/// The field holds a value in [min, max] (Float32: finite; every float signal of the table
/// spans all finite floats, table_checks.cpp).
[[nodiscard]] bool in_range(const SignalLayout& signal, std::uint64_t bits);

struct [[nodiscard]] Encoded {
  CanFrame frame{};
  std::uint16_t saturated_mask = 0;  ///< bit i: payload signal i was limited
  [[nodiscard]] bool saturated() const { return saturated_mask != 0; }
};

/// Frame of message with the given raw fields (each cut to its signal's length) and E2E
/// counter; saturated_mask stays 0 (the conversions above report it). Contract:
/// fields.size() equals message.signal_count.
[[nodiscard]] Encoded pack(const MessageLayout& message, std::span<const std::uint64_t> fields,
                           std::uint8_t counter);

/// Raw payload fields of a frame of message, in table order. Contract: the frame passed
/// check_integrity for this message; fields.size() >= message.signal_count.
void unpack(const MessageLayout& message, const CanFrame& frame, std::span<std::uint64_t> fields);

struct Integrity {
  RxStatus status = RxStatus::kUnknownId;
  const MessageLayout* message = nullptr;  ///< the table entry when the id is known
};

/// Stateless checks in order: known 11-bit id, DLC as in the table, CRC.
[[nodiscard]] Integrity check_integrity(const CanFrame& frame);

/// Every payload signal within [min, max]. Contract: frame.dlc == message.dlc.
[[nodiscard]] RxStatus check_ranges(const MessageLayout& message, const CanFrame& frame);

/// check_integrity, then check_ranges: everything but the counter sequence.
[[nodiscard]] RxStatus verify(const CanFrame& frame);

}  // namespace auv::protocol
