// AES-128 (FIPS 197), the block cipher under the bus authentication (issue 13 part 2:
// AES-128-CMAC tags, AES key wrap for key rotation).
//
// Constant time with respect to the key and the data: no table is indexed by a secret.
// encrypt() runs on bit planes (aes128_bitsliced.hpp: the sixteen S-boxes of a round are one
// tower-field circuit); the key expansion and decrypt() compute the S-box byte-wise, x^254
// in GF(2^8) (the multiplicative inverse, 0 -> 0) followed by the affine map, with a
// multiplication whose every step is masked rather than branched and a squaring that is
// the linear map it is, on eight bytes at once in a 64-bit word. MixColumns and its inverse
// are shifts and masked reductions. Measured (tests/bench/callgrind_crypto.sh, x86-64 -O3):
// 7,800 instructions per encrypted block, 8,000 per AES-CMAC of a 12-byte message. No heap,
// no exceptions: the expanded key is 176 bytes and its 11 x 8 planes 352 inside the object.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "firmware/crypto/aes128_bitsliced.hpp"

namespace auv::crypto {

inline constexpr std::size_t kAesBlockBytes = 16;
inline constexpr std::size_t kAes128KeyBytes = 16;

using AesBlock = std::array<std::uint8_t, kAesBlockBytes>;
using Aes128Key = std::array<std::uint8_t, kAes128KeyBytes>;

class Aes128 {
 public:
  /// Expands `key` (FIPS 197 section 5.2).
  explicit Aes128(std::span<const std::uint8_t, kAes128KeyBytes> key);

  /// One block, FIPS 197 section 5.1 (`in` and `out` may be the same block).
  [[nodiscard]] AesBlock encrypt(std::span<const std::uint8_t, kAesBlockBytes> in) const;
  /// The inverse cipher, FIPS 197 section 5.3.
  [[nodiscard]] AesBlock decrypt(std::span<const std::uint8_t, kAesBlockBytes> in) const;

 private:
  static constexpr int kRounds = 10;
  std::array<std::uint8_t, kAesBlockBytes*(kRounds + 1)> round_keys_{};
  std::array<bitsliced::Planes, kRounds + 1> round_key_planes_{};  ///< for encrypt()
};

/// The S-box and its inverse as computed above (exposed for the tests).
[[nodiscard]] std::uint8_t aes_sbox(std::uint8_t x);
[[nodiscard]] std::uint8_t aes_inverse_sbox(std::uint8_t x);

/// a * b in GF(2^8) modulo x^8 + x^4 + x^3 + x + 1, in constant time.
[[nodiscard]] std::uint8_t gf256_mul(std::uint8_t a, std::uint8_t b);

}  // namespace auv::crypto
