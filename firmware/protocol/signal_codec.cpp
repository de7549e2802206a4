// Fixed-point scaling, saturation and range checks of table signals.
#include "firmware/protocol/signal_codec.hpp"

#include <bit>
#include <cmath>
#include <cstddef>

#include "firmware/protocol/bits.hpp"
#include "firmware/protocol/e2e.hpp"
#include "firmware/protocol/table.hpp"

namespace auv::protocol {
namespace {

RawValue float32_to_raw(const Signal& signal, double physical) {
  RawValue out;
  double limited = physical;
  if (std::isnan(physical)) {
    limited = 0.0;
    out.saturated = true;
  } else if (physical > signal.max) {
    limited = signal.max;
    out.saturated = true;
  } else if (physical < signal.min) {
    limited = signal.min;
    out.saturated = true;
  }
  // limited is inside float's range, so the conversion is defined.
  out.bits = std::bit_cast<std::uint32_t>(static_cast<float>(limited));
  return out;
}

RawValue scaled_to_raw(const Signal& signal, double physical) {
  RawValue out;
  const std::int64_t lowest = raw_min(signal);
  const std::int64_t highest = raw_max(signal);
  std::int64_t raw = 0;
  const double steps = std::isnan(physical) ? -signal.offset / signal.factor
                                            : (physical - signal.offset) / signal.factor;
  out.saturated = std::isnan(physical);
  if (steps < static_cast<double>(lowest)) {
    raw = lowest;
    // Within half a step of the limit the value still rounds onto it.
    out.saturated = out.saturated || steps <= static_cast<double>(lowest) - 0.5;
  } else if (steps > static_cast<double>(highest)) {
    raw = highest;
    out.saturated = out.saturated || steps >= static_cast<double>(highest) + 0.5;
  } else {
    raw = round_to_int(steps);
  }
  out.bits = static_cast<std::uint64_t>(raw) & bits::mask(signal.length);
  return out;
}

std::int64_t raw_of(const Signal& signal, std::uint64_t bits) {
  return signal.kind == SignalKind::Signed ? bits::sign_extend(bits, signal.length)
                                           : static_cast<std::int64_t>(bits);
}

}  // namespace

RawValue to_raw(const Signal& signal, double physical) {
  return signal.kind == SignalKind::Float32 ? float32_to_raw(signal, physical)
                                            : scaled_to_raw(signal, physical);
}

double to_physical(const Signal& signal, std::uint64_t bits) {
  if (signal.kind == SignalKind::Float32) {
    return static_cast<double>(std::bit_cast<float>(static_cast<std::uint32_t>(bits)));
  }
  return static_cast<double>(raw_of(signal, bits)) * signal.factor + signal.offset;
}

bool in_range(const Signal& signal, std::uint64_t bits) {
  if (signal.kind == SignalKind::Float32) {
    const double value = to_physical(signal, bits);
    return std::isfinite(value) && value >= signal.min && value <= signal.max;
  }
  const std::int64_t raw = raw_of(signal, bits);
  return raw >= raw_min(signal) && raw <= raw_max(signal);
}

Encoded pack(const Message& message, std::span<const double> values, std::uint8_t counter) {
  Encoded out;
  out.frame.id = message.id;
  out.frame.dlc = message.dlc;
  std::uint64_t word = 0;
  const std::size_t count =
      values.size() < message.signals.size() ? values.size() : message.signals.size();
  for (std::size_t i = 0; i < count; ++i) {
    const Signal& signal = message.signals[i];
    const RawValue raw = to_raw(signal, values[i]);
    word = bits::insert(word, signal.start_bit, signal.length, raw.bits);
    if (raw.saturated) {
      out.saturated_mask = static_cast<std::uint16_t>(out.saturated_mask | (1u << i));
    }
  }
  bits::store(word, out.frame);
  e2e::protect(out.frame, counter);
  return out;
}

void unpack(const Message& message, const CanFrame& frame, std::span<double> values) {
  const std::uint64_t word = bits::load(frame);
  const std::size_t count =
      values.size() < message.signals.size() ? values.size() : message.signals.size();
  for (std::size_t i = 0; i < count; ++i) {
    const Signal& signal = message.signals[i];
    values[i] = to_physical(signal, bits::extract(word, signal.start_bit, signal.length));
  }
}

Integrity check_integrity(const CanFrame& frame) {
  Integrity out;
  if (frame.id > kMaxStandardId) {
    return out;
  }
  out.message = find_message(frame.id);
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

RxStatus check_ranges(const Message& message, const CanFrame& frame) {
  const std::uint64_t word = bits::load(frame);
  for (const Signal& signal : message.signals) {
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
