// Independent references for the protocol tests: bit-by-bit field extraction and a
// bit-by-bit CRC-8, written without the library's word-based code so that the two can
// disagree when either is wrong.
#pragma once

#include <cstdint>
#include <initializer_list>
#include <span>

#include "firmware/crypto/cmac.hpp"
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

/// E2E CRC of a frame as the protocol defines it, from first principles: data id 0x5000 +
/// id (protocol version 6), low byte then high byte, then bytes 1..dlc-1; init 0, no xor.
inline std::uint8_t e2e_crc(const auv::protocol::CanFrame& frame) {
  const unsigned data_id = 0x7000u + frame.id;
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

/// CRC-32P4 (AUTOSAR E2E profile 4) one bit at a time, MSB first on bit-reversed bytes:
/// polynomial 0xF4ACFB13 as written, init 0xFFFFFFFF, reflected in and out, xorout
/// 0xFFFFFFFF. Nothing shared with the library's reflected nibble table.
inline std::uint32_t crc32p4(const std::uint8_t* bytes, unsigned count) {
  const auto reverse = [](std::uint32_t x, int bits) {
    std::uint32_t r = 0;
    for (int i = 0; i < bits; ++i) {
      r = (r << 1) | ((x >> i) & 1u);
    }
    return r;
  };
  std::uint32_t crc = 0xFFFFFFFFu;
  for (unsigned k = 0; k < count; ++k) {
    crc ^= reverse(bytes[k], 8) << 24;
    for (int bit = 0; bit < 8; ++bit) {
      crc = (crc & 0x80000000u) != 0 ? (crc << 1) ^ 0xF4ACFB13u : crc << 1;
    }
  }
  return reverse(crc, 32) ^ 0xFFFFFFFFu;
}

/// A seal's tag from first principles (docs/security.md): the first 4 bytes of the
/// AES-CMAC of the freshness value (4 bytes, low first), the seal's data id and bytes 1..3,
/// then each member's data id and bytes 0..DLC-1, in the order given.
inline std::uint32_t seal_tag(const auv::crypto::CmacKey& key, std::uint32_t freshness,
                              const auv::protocol::CanFrame& seal,
                              std::initializer_list<auv::protocol::CanFrame> members) {
  std::uint8_t bytes[256];
  unsigned n = 0;
  for (unsigned i = 0; i < 4; ++i) {
    bytes[n++] = static_cast<std::uint8_t>(freshness >> (8 * i));
  }
  const auto put = [&](const auv::protocol::CanFrame& f, unsigned from, unsigned to) {
    const unsigned data_id = 0x7000u + f.id;
    bytes[n++] = static_cast<std::uint8_t>(data_id & 0xFFu);
    bytes[n++] = static_cast<std::uint8_t>(data_id >> 8);
    for (unsigned i = from; i < to; ++i) {
      bytes[n++] = f.data[i];
    }
  };
  put(seal, 1, 4);
  for (const auv::protocol::CanFrame& m : members) {
    put(m, 0, m.dlc);
  }
  const auv::crypto::AesBlock mac = auv::crypto::aes_cmac(key, std::span(bytes, n));
  return mac[0] | static_cast<std::uint32_t>(mac[1]) << 8 |
         static_cast<std::uint32_t>(mac[2]) << 16 | static_cast<std::uint32_t>(mac[3]) << 24;
}

}  // namespace reference
