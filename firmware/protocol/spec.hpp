// The vocabulary of the message table: nodes, signals, messages, and what follows from a
// signal's description (its raw range). No values live here; table.hpp holds them.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>

namespace auv::protocol {

/// Bus participants. SIM stands for everything that is not the autopilot: on a vehicle the
/// navigation unit, the propeller and fin nodes and the operator's link.
enum class Node : std::uint8_t { Autopilot, Sim };

enum class SignalKind : std::uint8_t {
  Unsigned,  ///< raw is an unsigned integer, physical = raw * factor + offset
  Signed,    ///< raw is two's complement, physical = raw * factor + offset
  Float32,   ///< raw is an IEEE-754 binary32 (length 32, factor 1, offset 0)
};

/// A label for one raw value of an enumerated signal (DBC VAL_).
struct ValueName {
  std::int64_t raw;
  std::string_view name;
};

struct Signal {
  std::string_view name;   ///< DBC signal name; equals the field name of the typed struct
  std::uint8_t start_bit;  ///< least significant bit, Intel numbering
  std::uint8_t length;     ///< bits, 1..32
  SignalKind kind;
  double factor;          ///< physical units per raw step (> 0)
  double offset;          ///< physical value of raw 0
  double min;             ///< smallest valid physical value
  double max;             ///< largest valid physical value
  std::string_view unit;  ///< SI unit as written in the DBC
  std::string_view comment;
  std::span<const ValueName> values;  ///< labels of an enumerated signal, else empty
  /// The raw values that decode to [min, max], derived from the fields above by the table's
  /// makers (with_raw_range) and checked at compile time (table_checks.cpp): the receive
  /// and send paths compare against them instead of dividing per signal and frame, which
  /// on an FPU-less or single-precision core is a software double division.
  /// 32 bits each suffice (signals are at most 32 bits long; table_checks.cpp) and keep the
  /// table 8 bytes a signal smaller than int64 would on a node's flash.
  std::int32_t valid_raw_min = 0;
  std::uint32_t valid_raw_max = 0;
  /// A scaled signal's factor and offset as integers, also filled in by with_raw_range:
  /// raw steps per physical unit (1 / factor, whole for every signal of the table) and the
  /// offset in steps (offset / factor, whole too); the codec scales with these alone
  /// (integer_scaling.hpp), so a node image has no double arithmetic. 0 for Float32.
  std::int32_t steps_per_unit = 0;
  std::int32_t offset_steps = 0;
};

/// Message::sealed_by of a seal (no message has id 0).
inline constexpr std::uint16_t kIsSeal = 0;

struct Message {
  std::uint16_t id;       ///< 11-bit CAN identifier; lower wins arbitration
  std::string_view name;  ///< DBC message name
  std::uint8_t dlc;       ///< fixed data length, bytes
  Node sender;
  Node receiver;
  std::uint16_t period_ms;          ///< 0: sent on event
  std::span<const Signal> signals;  ///< payload signals, ascending start bit (header excluded)
  std::string_view comment;
  /// Id of the seal message that commits this message's frames (docs/protocol.md, "Seals");
  /// kIsSeal for a seal itself.
  std::uint16_t sealed_by;
};

/// Most payload signals one message may have (bounds the per-message value arrays).
inline constexpr std::size_t kMaxSignals = 16;

/// Physical value -> raw step count; round half away from zero. Contract: |x| < 2^62.
/// The fraction is taken apart from the integer part (both exact), not as trunc(x + 0.5),
/// which rounds 0.49999999999999994 up and odd integers above 2^52 one step too far.
[[nodiscard]] constexpr std::int64_t round_to_int(double x) {
  const double magnitude = x < 0.0 ? -x : x;
  const auto whole = static_cast<std::int64_t>(magnitude);
  const std::int64_t rounded = magnitude - static_cast<double>(whole) >= 0.5 ? whole + 1 : whole;
  return x < 0.0 ? -rounded : rounded;
}

/// The raw values a signal's bits can hold (Float32: the bit patterns).
[[nodiscard]] constexpr std::int64_t representable_min(const Signal& s) {
  return s.kind == SignalKind::Signed ? -(std::int64_t{1} << (s.length - 1u)) : 0;
}
[[nodiscard]] constexpr std::int64_t representable_max(const Signal& s) {
  return s.kind == SignalKind::Signed ? (std::int64_t{1} << (s.length - 1u)) - 1
                                      : (std::int64_t{1} << s.length) - 1;
}

/// The raw values that decode to [min, max], from the signal's description: the valid part
/// of the representable range. Meaningless for Float32, whose validity is checked on the
/// decoded value.
[[nodiscard]] constexpr std::int64_t derived_raw_min(const Signal& s) {
  return round_to_int((s.min - s.offset) / s.factor);
}
[[nodiscard]] constexpr std::int64_t derived_raw_max(const Signal& s) {
  return round_to_int((s.max - s.offset) / s.factor);
}

/// A scaled signal's factor and offset as integers: steps per unit N = 1 / factor and the
/// offset in steps (offset * N). Exact when both are whole (within 1e-9 relative).
struct IntegerScale {
  std::int64_t steps_per_unit = 0;
  std::int64_t offset_steps = 0;
  bool exact = false;
};

[[nodiscard]] constexpr IntegerScale integer_scale(const Signal& s) {
  IntegerScale out;
  if (s.kind == SignalKind::Float32 || !(s.factor > 0.0) || s.factor > 1.0) {
    return out;
  }
  const double n = 1.0 / s.factor;
  const std::int64_t whole_n = round_to_int(n);
  const double offset_steps = s.offset * static_cast<double>(whole_n);
  const std::int64_t whole_offset = round_to_int(offset_steps);
  const auto near = [](double a, double b) {
    const double d = a > b ? a - b : b - a;
    return d <= 1e-9 * (a > 0.0 ? a : -a) + 1e-12;
  };
  out.steps_per_unit = whole_n;
  out.offset_steps = whole_offset;
  out.exact = whole_n > 0 && whole_n < (std::int64_t{1} << 24) &&
              near(n, static_cast<double>(whole_n)) &&
              near(offset_steps, static_cast<double>(whole_offset)) &&
              whole_offset > -(std::int64_t{1} << 31) && whole_offset < (std::int64_t{1} << 31);
  return out;
}

/// The signal with its valid raw range and integer scale filled in (table_checks.cpp
/// refuses a table whose scaled signal has no exact integer scale).
[[nodiscard]] constexpr Signal with_raw_range(Signal s) {
  if (s.kind != SignalKind::Float32) {
    s.valid_raw_min = static_cast<std::int32_t>(derived_raw_min(s));
    s.valid_raw_max = static_cast<std::uint32_t>(derived_raw_max(s));
    const IntegerScale scale = integer_scale(s);
    s.steps_per_unit = static_cast<std::int32_t>(scale.steps_per_unit);
    s.offset_steps = static_cast<std::int32_t>(scale.offset_steps);
  }
  return s;
}

/// The valid raw range as stored (equal to derived_raw_min/max: table_checks.cpp).
[[nodiscard]] constexpr std::int64_t raw_min(const Signal& s) {
  return s.valid_raw_min;
}
[[nodiscard]] constexpr std::int64_t raw_max(const Signal& s) {
  return s.valid_raw_max;
}

}  // namespace auv::protocol
