// Typed codec: encode(message struct, counter) -> frame, decode(frame) -> message struct.
//
//   const Encoded e = encode(NavPosition{.north_m = 12.5f, .east_m = -3.0f, .valid = true}, c);
//   if (e.saturated()) { ... a value was limited to its range ... }
//   const Decoded<NavPosition> d = decode<NavPosition>(frame);
//   if (d.ok()) { use(d.message); }
//
// decode checks everything that one frame can show (id, DLC, CRC, ranges); the counter
// sequence needs history and is RxChecker's job. A frame RxChecker committed
// (CommittedFrame) has been checked already: decoding it only reads the payload.
#pragma once

#include <concepts>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>
#include <type_traits>

#include "firmware/protocol/can_frame.hpp"
#include "firmware/protocol/committed_frame.hpp"
#include "firmware/protocol/e2e.hpp"
#include "firmware/protocol/messages.hpp"
#include "firmware/protocol/signal_codec.hpp"
#include "firmware/protocol/status.hpp"
#include "firmware/protocol/table.hpp"

namespace auv::protocol {

template <class M>
concept WireMessage = requires(M& m) {
  { M::kId } -> std::convertible_to<std::uint16_t>;
  M::visit(m, [](auto&) {});
};

namespace codec_detail {

/// A field's raw bits for its signal, limited to the signal's range (saturated reported).
template <class T>
RawValue to_raw(const SignalLayout& signal, const T& field) {
  if constexpr (std::is_same_v<T, bool>) {
    return integer_to_raw(signal, field ? 1 : 0);
  } else if constexpr (std::is_enum_v<T>) {
    return integer_to_raw(signal,
                          static_cast<std::int64_t>(static_cast<std::underlying_type_t<T>>(field)));
  } else if constexpr (std::is_integral_v<T>) {
    static_assert(sizeof(T) <= 4, "a signal is at most 32 bits long");
    return integer_to_raw(signal, static_cast<std::int64_t>(field));
  } else {
    static_assert(std::is_same_v<T, float>);
    return float_to_raw(signal, field);
  }
}

/// Contract: bits came out of a range-checked frame, so they fit T.
template <class T>
void from_raw(const SignalLayout& signal, std::uint64_t bits, T& field) {
  if constexpr (std::is_same_v<T, bool>) {
    field = bits != 0;
  } else if constexpr (std::is_enum_v<T>) {
    field = static_cast<T>(static_cast<std::underlying_type_t<T>>(bits));
  } else if constexpr (std::is_integral_v<T>) {
    field = static_cast<T>(bits);
  } else {
    field = raw_to_float(signal, bits);
  }
}

/// A field type suits a signal: bool <-> one bit, enum <-> labelled integer, integer <->
/// unscaled integer whose range fits, float <-> anything numeric.
template <class T>
constexpr bool field_suits(const Signal& s) {
  if constexpr (std::is_same_v<T, bool>) {
    return s.length == 1 && s.kind == SignalKind::Unsigned;
  } else if constexpr (std::is_enum_v<T>) {
    using U = std::underlying_type_t<T>;
    return !s.values.empty() && s.factor == 1.0 && s.offset == 0.0 && s.min >= 0.0 &&
           s.max <= static_cast<double>(std::numeric_limits<U>::max());
  } else if constexpr (std::is_integral_v<T>) {
    return s.kind == SignalKind::Unsigned && s.factor == 1.0 && s.offset == 0.0 && s.min >= 0.0 &&
           s.max <= static_cast<double>(std::numeric_limits<T>::max());
  } else {
    return std::is_same_v<T, float>;
  }
}

}  // namespace codec_detail

/// The table index of a message type.
template <WireMessage M>
inline constexpr std::size_t kTableIndex = message_index(M::kId);

/// The table entry of a message type (compile-time checks and the host's tools).
template <WireMessage M>
[[nodiscard]] constexpr const Message& spec_of() {
  static_assert(kTableIndex<M> < kMessageCount, "message type has no table entry");
  return kMessages[kTableIndex<M>];
}

/// The run-time layout of a message type (layout.hpp).
template <WireMessage M>
[[nodiscard]] constexpr const MessageLayout& layout_of() {
  static_assert(kTableIndex<M> < kMessageCount, "message type has no table entry");
  return kLayouts[kTableIndex<M>];
}

/// Compile-time check that M's visit() walks the table's signals: same count, suitable types.
template <WireMessage M>
[[nodiscard]] constexpr bool fields_match_table() {
  const Message& spec = spec_of<M>();
  M m{};
  std::size_t count = 0;
  bool suits = true;
  M::visit(m, [&](auto& field) {
    using T = std::remove_cvref_t<decltype(field)>;
    suits =
        suits && count < spec.signals.size() && codec_detail::field_suits<T>(spec.signals[count]);
    ++count;
  });
  return suits && count == spec.signals.size();
}

/// The raw fields of a message in table order and which of them were limited.
template <WireMessage M>
[[nodiscard]] Encoded encode(const M& message, std::uint8_t counter) {
  static_assert(fields_match_table<M>(), "visit() does not match the table's signals");
  const MessageLayout& layout = layout_of<M>();
  const std::span<const SignalLayout> signals = signals_of(layout);
  RawFields fields{};
  std::uint16_t saturated = 0;
  std::size_t i = 0;
  M::visit(message, [&](const auto& field) {
    const RawValue raw = codec_detail::to_raw(signals[i], field);
    fields[i] = raw.bits;
    saturated = static_cast<std::uint16_t>(saturated | (raw.saturated ? 1u << i : 0u));
    ++i;
  });
  Encoded out = pack(layout, std::span<const std::uint64_t>(fields).first(signals.size()), counter);
  out.saturated_mask = saturated;
  return out;
}

template <WireMessage M>
struct [[nodiscard]] Decoded {
  RxStatus status = RxStatus::kUnknownId;
  M message{};               ///< meaningful only when ok()
  std::uint8_t counter = 0;  ///< E2E counter of the frame
  [[nodiscard]] bool ok() const { return status == RxStatus::kOk; }
};

namespace codec_detail {

/// The payload of a frame already checked to be a valid M.
template <WireMessage M>
void read_payload(const CanFrame& frame, Decoded<M>& out) {
  const MessageLayout& layout = layout_of<M>();
  const std::span<const SignalLayout> signals = signals_of(layout);
  RawFields fields{};
  unpack(layout, frame, fields);
  std::size_t i = 0;
  M::visit(out.message, [&](auto& field) {
    codec_detail::from_raw(signals[i], fields[i], field);
    ++i;
  });
  out.counter = e2e::counter_of(frame);
  out.status = RxStatus::kOk;
}

}  // namespace codec_detail

template <WireMessage M>
[[nodiscard]] Decoded<M> decode(const CanFrame& frame) {
  static_assert(fields_match_table<M>(), "visit() does not match the table's signals");
  Decoded<M> out;
  if (frame.id != M::kId) {
    return out;
  }
  out.status = verify(frame);
  if (out.status == RxStatus::kOk) {
    codec_detail::read_payload(frame, out);
  }
  return out;
}

/// decode() of a frame RxChecker committed: its id, DLC, CRC and ranges were checked there.
template <WireMessage M>
[[nodiscard]] Decoded<M> decode(const CommittedFrame& committed) {
  static_assert(fields_match_table<M>(), "visit() does not match the table's signals");
  Decoded<M> out;
  if (committed.frame().id == M::kId) {
    codec_detail::read_payload(committed.frame(), out);
  }
  return out;
}

}  // namespace auv::protocol
