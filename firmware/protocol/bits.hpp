// Little-endian (Intel) bit fields in a CAN payload: the payload is one 64-bit word whose
// bit k is bit (k % 8) of byte (k / 8), which is how DBC "@1" signals number their bits.
#pragma once

#include <cstdint>

#include "firmware/protocol/can_frame.hpp"

namespace auv::protocol::bits {

/// Bytes 0..dlc-1 as a little-endian word; bytes beyond dlc read as zero.
[[nodiscard]] constexpr std::uint64_t load(const CanFrame& frame) {
  std::uint64_t word = 0;
  const std::uint8_t dlc = frame.dlc < kMaxDlc ? frame.dlc : kMaxDlc;
  for (std::uint8_t i = 0; i < dlc; ++i) {
    word |= static_cast<std::uint64_t>(frame.data[i]) << (8u * i);
  }
  return word;
}

/// Writes all 8 bytes of the word into the frame (dlc is left alone).
constexpr void store(std::uint64_t word, CanFrame& frame) {
  for (std::uint8_t i = 0; i < kMaxDlc; ++i) {
    frame.data[i] = static_cast<std::uint8_t>(word >> (8u * i));
  }
}

[[nodiscard]] constexpr std::uint64_t mask(std::uint8_t length) {
  return length >= 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << length) - 1u;
}

/// The field [start, start + length) as an unsigned value. Contract: start + length <= 64.
[[nodiscard]] constexpr std::uint64_t extract(std::uint64_t word, std::uint8_t start,
                                              std::uint8_t length) {
  return (word >> start) & mask(length);
}

/// The word with field [start, start + length) replaced by the low bits of value.
[[nodiscard]] constexpr std::uint64_t insert(std::uint64_t word, std::uint8_t start,
                                             std::uint8_t length, std::uint64_t value) {
  const std::uint64_t field = mask(length) << start;
  return (word & ~field) | ((value << start) & field);
}

/// Two's-complement reading of a length-bit field. Contract: 1 <= length <= 64.
[[nodiscard]] constexpr std::int64_t sign_extend(std::uint64_t field, std::uint8_t length) {
  const std::uint64_t sign = std::uint64_t{1} << (length - 1u);
  const std::uint64_t value = field & mask(length);
  // (value ^ sign) - sign, done in unsigned arithmetic so it never overflows.
  return static_cast<std::int64_t>((value ^ sign) - sign);
}

}  // namespace auv::protocol::bits
