// Integer scaling, saturation and range checks of table signals.
#include "firmware/protocol/signal_codec.hpp"

#include <bit>
#include <cstddef>

#include "firmware/contract/contract.hpp"
#include "firmware/protocol/bits.hpp"
#include "firmware/protocol/e2e.hpp"
#include "firmware/protocol/integer_scaling.hpp"
#include "firmware/protocol/table.hpp"

namespace auv::protocol {
namespace {

constexpr std::uint32_t kFloatSignBit = 0x80000000u;
constexpr std::uint32_t kFloatExponentMask = 0x7F800000u;
constexpr std::uint32_t kFloatLargestFinite = 0x7F7FFFFFu;
/// |x| >= 2^36 (biased exponent 127 + 36): beyond every scaled signal's range (at most 2^32
/// steps of at least one step per unit, plus an offset below 2^31 steps), and below the
/// 2^60 that scaled_steps takes with 2^24 steps per unit.
constexpr std::uint32_t kFloatBeyondEveryScale = (127u + 36u) << 23;

bool is_nan(std::uint32_t bits) {
  return (bits & ~kFloatSignBit) > kFloatExponentMask;
}

RawValue limited(std::int64_t raw, const SignalLayout& signal, bool saturated) {
  const std::int64_t lowest = raw_min(signal);
  const std::int64_t highest = raw_max(signal);
  RawValue out;
  out.saturated = saturated || raw < lowest || raw > highest;
  const std::int64_t in = raw < lowest ? lowest : (raw > highest ? highest : raw);
  out.bits = static_cast<std::uint64_t>(in) & bits::mask(signal.length);
  return out;
}

RawValue float32_to_raw(std::uint32_t bits) {
  RawValue out;
  if (is_nan(bits)) {
    out.saturated = true;                                          // bits 0: +0.0f
  } else if ((bits & kFloatExponentMask) == kFloatExponentMask) {  // an infinity
    out.saturated = true;
    out.bits = (bits & kFloatSignBit) | kFloatLargestFinite;
  } else {
    out.bits = bits;
  }
  return out;
}

std::int64_t raw_of(const SignalLayout& signal, std::uint64_t bits) {
  return signal.kind == SignalKind::Signed ? bits::sign_extend(bits, signal.length)
                                           : static_cast<std::int64_t>(bits);
}

}  // namespace

RawValue float_to_raw(const SignalLayout& signal, float physical) {
  const std::uint32_t bits = std::bit_cast<std::uint32_t>(physical);
  if (signal.kind == SignalKind::Float32) {
    return float32_to_raw(bits);
  }
  if (is_nan(bits)) {
    return limited(-std::int64_t{signal.offset_steps}, signal, true);
  }
  if ((bits & ~kFloatSignBit) >= kFloatBeyondEveryScale) {  // includes the infinities
    return limited((bits & kFloatSignBit) != 0 ? raw_min(signal) : raw_max(signal), signal, true);
  }
  return limited(scaled_steps(physical, signal.steps_per_unit, signal.offset_steps), signal, false);
}

RawValue integer_to_raw(const SignalLayout& signal, std::int64_t value) {
  return limited(value, signal, false);
}

float raw_to_float(const SignalLayout& signal, std::uint64_t bits) {
  if (signal.kind == SignalKind::Float32) {
    return std::bit_cast<float>(static_cast<std::uint32_t>(bits));
  }
  return steps_to_float(raw_of(signal, bits) + signal.offset_steps, signal.steps_per_unit);
}

bool in_range(const SignalLayout& signal, std::uint64_t bits) {
  if (signal.kind == SignalKind::Float32) {
    return (static_cast<std::uint32_t>(bits) & kFloatExponentMask) != kFloatExponentMask;
  }
  const std::int64_t raw = raw_of(signal, bits);
  return raw >= raw_min(signal) && raw <= raw_max(signal);
}

Encoded pack(const MessageLayout& message, std::span<const std::uint64_t> fields,
             std::uint8_t counter) {
  AUV_EXPECTS(fields.size() == message.signal_count);  // else: the fields there are, packed
  Encoded out;
  out.frame.id = message.id;
  out.frame.dlc = message.dlc;
  std::uint64_t word = 0;
  const std::span<const SignalLayout> signals = signals_of(message);
  const std::size_t count = fields.size() < signals.size() ? fields.size() : signals.size();
  for (std::size_t i = 0; i < count; ++i) {
    const SignalLayout& signal = signals[i];
    word = bits::insert(word, signal.start_bit, signal.length, fields[i]);  // cut to length
  }
  bits::store(word, out.frame);
  e2e::protect(out.frame, counter);
  return out;
}

void unpack(const MessageLayout& message, const CanFrame& frame, std::span<std::uint64_t> fields) {
  AUV_EXPECTS(fields.size() >= message.signal_count);  // else: as many as fit
  const std::uint64_t word = bits::load(frame);
  const std::span<const SignalLayout> signals = signals_of(message);
  const std::size_t count = fields.size() < signals.size() ? fields.size() : signals.size();
  for (std::size_t i = 0; i < count; ++i) {
    const SignalLayout& signal = signals[i];
    fields[i] = bits::extract(word, signal.start_bit, signal.length);
  }
}

Integrity check_integrity(const CanFrame& frame) {
  Integrity out;
  if (frame.id > kMaxStandardId) {
    return out;
  }
  out.message = find_layout(frame.id);
  if (out.message == nullptr) {
    return out;
  }
  if (frame.dlc != out.message->dlc) {
    out.status = RxStatus::kWrongDlc;
  } else if (e2e::compute_crc(frame) != frame.data[0]) {
    out.status = RxStatus::kBadCrc;
  } else {
    out.status = RxStatus::kOk;
  }
  return out;
}

RxStatus check_ranges(const MessageLayout& message, const CanFrame& frame) {
  AUV_EXPECTS(frame.dlc == message.dlc);  // check_integrity first; bits past dlc read as 0
  const std::uint64_t word = bits::load(frame);
  for (const SignalLayout& signal : signals_of(message)) {
    if (!in_range(signal, bits::extract(word, signal.start_bit, signal.length))) {
      return RxStatus::kOutOfRange;
    }
  }
  return RxStatus::kOk;
}

RxStatus verify(const CanFrame& frame) {
  const Integrity integrity = check_integrity(frame);
  if (integrity.status != RxStatus::kOk) {
    return integrity.status;
  }
  return check_ranges(*integrity.message, frame);
}

}  // namespace auv::protocol
