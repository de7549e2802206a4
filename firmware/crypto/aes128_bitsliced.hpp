// AES-128 encryption on bit planes (FIPS 197), constant time: the sixteen S-boxes of a
// round are one Boolean circuit (the inverse in a tower field), and nothing is indexed or
// branched on by data. What Aes128::encrypt runs (aes128.hpp); the byte-wise, eight-bytes-
// a-word implementation stays for the key expansion and the inverse cipher. Measured
// (tests/bench/callgrind_crypto.sh, x86-64): see docs/security.md "Cost".
#pragma once

#include <array>
#include <cstdint>
#include <span>

namespace auv::crypto::bitsliced {

/// Plane i: bit i of each of the 16 bytes (byte k at bit k).
using Planes = std::array<std::uint32_t, 8>;

[[nodiscard]] Planes to_planes(std::span<const std::uint8_t, 16> block);
[[nodiscard]] std::array<std::uint8_t, 16> from_planes(const Planes& planes);

/// One block under the eleven round keys (as planes).
[[nodiscard]] Planes encrypt(const std::array<Planes, 11>& round_keys, const Planes& in);

/// The S-box computed by this circuit (for the tests: all 256 inputs against FIPS 197's).
[[nodiscard]] std::uint8_t sbox(std::uint8_t x);

}  // namespace auv::crypto::bitsliced
