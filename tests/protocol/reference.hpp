// Independent references for the protocol tests: bit-by-bit field extraction and a
// bit-by-bit CRC-8, written without the library's word-based code so that the two can
// disagree when either is wrong.
#pragma once

#include <cstdint>
#include <initializer_list>

#include "firmware/protocol/can_frame.hpp"

namespace reference {

/// Field [start, start + length) of the frame, bit k being bit k%8 of byte k/8.
inline std::int64_t field(const auv::protocol::CanFrame& frame, unsigned start, unsigned length,
                          bool is_signed) {
  std::uint64_t value = 0;
  for (unsigned k = 0; k < length; ++k) {
    const unsigned bit = start + k;
    const unsigned byte_value = frame.data[bit / 8];
    if (((byte_value >> (bit % 8)) & 1u) != 0) {
      value |= std::uint64_t{1} << k;
    }
  }
  if (is_signed && length < 64 && ((value >> (length - 1)) & 1u) != 0) {
    return static_cast<std::int64_t>(value) - (std::int64_t{1} << length);
  }
  return static_cast<std::int64_t>(value);
}

/// CRC-8, polynomial 0x1D, MSB first, one bit at a time.
inline std::uint8_t crc8(std::initializer_list<std::uint8_t> bytes, std::uint8_t init,
                         std::uint8_t xor_out) {
  unsigned crc = init;
  for (const std::uint8_t byte : bytes) {
    for (int bit = 7; bit >= 0; --bit) {
      const unsigned in = (static_cast<unsigned>(byte) >> bit) & 1u;
      const unsigned top = (crc >> 7) & 1u;
      crc = (crc << 1) & 0xFFu;
      if ((in ^ top) != 0) {
        crc ^= 0x1Du;
      }
    }
  }
  return static_cast<std::uint8_t>(crc ^ xor_out);
}

/// E2E CRC of a frame as the protocol defines it, from first principles: data id 0x2000 +
/// id (protocol version 2), low byte then high byte, then bytes 1..dlc-1; init 0, no xor.
inline std::uint8_t e2e_crc(const auv::protocol::CanFrame& frame) {
  const unsigned data_id = 0x2000u + frame.id;
  unsigned crc = 0;
  auto feed = [&crc](unsigned byte) {
    for (int bit = 7; bit >= 0; --bit) {
      const unsigned in = (byte >> bit) & 1u;
      const unsigned top = (crc >> 7) & 1u;
      crc = (crc << 1) & 0xFFu;
      if ((in ^ top) != 0) {
        crc ^= 0x1Du;
      }
    }
  };
  feed(data_id & 0xFFu);
  feed(data_id >> 8);
  for (unsigned i = 1; i < frame.dlc; ++i) {
    feed(frame.data[i]);
  }
  return static_cast<std::uint8_t>(crc);
}

}  // namespace reference
