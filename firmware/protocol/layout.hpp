// The message table as the run time reads it: for each message its id, length, ends and
// seal, and for each signal where its bits are and what its raw steps mean, in integers
// (about 20 bytes a signal). Made at compile time from table.hpp's descriptions, whose
// names, comments, units and double factors are for the DBC, the docs and the host's
// tools: code that reads only layouts keeps them out of a node's image (15.6 KB of flash on
// the Cortex-M4F; the flight image's check refuses them, table_checks.cpp holds the
// layouts to the descriptions).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "firmware/protocol/spec.hpp"
#include "firmware/protocol/table.hpp"

namespace auv::protocol {

struct SignalLayout {
  std::uint8_t start_bit = 0;  ///< least significant bit, Intel numbering
  std::uint8_t length = 0;     ///< bits, 1..32
  SignalKind kind = SignalKind::Unsigned;
  std::int32_t raw_min = 0;  ///< the valid raw range (spec.hpp, Signal)
  std::uint32_t raw_max = 0;
  std::int32_t steps_per_unit = 0;  ///< 1 / factor (0 for Float32)
  std::int32_t offset_steps = 0;    ///< offset / factor
};

struct MessageLayout {
  std::uint16_t id = 0;
  std::uint16_t sealed_by = 0;  ///< Message::sealed_by (kIsSeal for a seal)
  std::uint8_t dlc = 0;
  Node sender = Node::Autopilot;
  Node receiver = Node::Sim;
  std::uint8_t signal_count = 0;
  std::uint16_t first_signal = 0;  ///< index of its first signal in kSignalLayouts
};

namespace layout_detail {

constexpr std::size_t total_signals() {
  std::size_t n = 0;
  for (const Message& m : kMessages) {
    n += m.signals.size();
  }
  return n;
}

}  // namespace layout_detail

inline constexpr std::size_t kSignalCount = layout_detail::total_signals();

/// Every message's signals, message after message in table order.
inline constexpr std::array<SignalLayout, kSignalCount> kSignalLayouts = [] {
  std::array<SignalLayout, kSignalCount> out{};
  std::size_t n = 0;
  for (const Message& m : kMessages) {
    for (const Signal& s : m.signals) {
      out[n++] = {s.start_bit,     s.length,         s.kind,        s.valid_raw_min,
                  s.valid_raw_max, s.steps_per_unit, s.offset_steps};
    }
  }
  return out;
}();

/// One layout per message, in table order (index i is kMessages[i]).
inline constexpr std::array<MessageLayout, kMessageCount> kLayouts = [] {
  std::array<MessageLayout, kMessageCount> out{};
  std::size_t first = 0;
  for (std::size_t i = 0; i < kMessageCount; ++i) {
    const Message& m = kMessages[i];
    out[i] = {m.id,
              m.sealed_by,
              m.dlc,
              m.sender,
              m.receiver,
              static_cast<std::uint8_t>(m.signals.size()),
              static_cast<std::uint16_t>(first)};
    first += m.signals.size();
  }
  return out;
}();

/// The payload signals of a message, in table order.
[[nodiscard]] constexpr std::span<const SignalLayout> signals_of(const MessageLayout& m) {
  return std::span<const SignalLayout>(kSignalLayouts).subspan(m.first_signal, m.signal_count);
}

/// The layout of id, or nullptr when the id is not in the table.
[[nodiscard]] constexpr const MessageLayout* find_layout(std::uint32_t id) {
  const std::size_t index = message_index(id);
  return index < kMessageCount ? &kLayouts[index] : nullptr;
}

/// The layout's index in the table. Contract: m is an element of kLayouts.
[[nodiscard]] inline std::size_t index_of(const MessageLayout& m) {
  return static_cast<std::size_t>(&m - kLayouts.data());
}

[[nodiscard]] constexpr std::int64_t raw_min(const SignalLayout& s) {
  return s.raw_min;
}
[[nodiscard]] constexpr std::int64_t raw_max(const SignalLayout& s) {
  return s.raw_max;
}

}  // namespace auv::protocol
