// AES-128-CMAC (cmac.hpp).
#include "firmware/crypto/cmac.hpp"

namespace auv::crypto {

namespace {

using u8 = std::uint8_t;

/// K << 1 in GF(2^128), reduced by R_128 = 0x87 when the top bit falls out (RFC 4493
/// section 2.3), masked rather than branched.
AesBlock double_block(const AesBlock& in) {
  AesBlock out{};
  for (std::size_t i = 0; i + 1 < kAesBlockBytes; ++i) {
    out[i] = static_cast<u8>(static_cast<u8>(in[i] << 1) | static_cast<u8>(in[i + 1] >> 7));
  }
  const u8 carry = static_cast<u8>(0u - static_cast<unsigned>(in[0] >> 7));
  out[kAesBlockBytes - 1] =
      static_cast<u8>(static_cast<u8>(in[kAesBlockBytes - 1] << 1) ^ (0x87 & carry));
  return out;
}

}  // namespace

AesBlock aes_cmac(const Aes128& cipher, std::span<const std::uint8_t> message) {
  const AesBlock zero{};
  const AesBlock k1 = double_block(cipher.encrypt(zero));
  const AesBlock k2 = double_block(k1);

  const std::size_t n = message.size();
  // The blocks before the last one (a message of 16 k bytes, k >= 1, ends on a whole block).
  const std::size_t full_before_last = n == 0 ? 0 : (n - 1) / kAesBlockBytes;
  AesBlock x{};
  for (std::size_t b = 0; b < full_before_last; ++b) {
    for (std::size_t i = 0; i < kAesBlockBytes; ++i) {
      x[i] = static_cast<u8>(x[i] ^ message[b * kAesBlockBytes + i]);
    }
    x = cipher.encrypt(x);
  }
  // The last block: whole, xor K1; partial or empty, padded with 10...0, xor K2.
  const std::size_t offset = full_before_last * kAesBlockBytes;
  const std::size_t rest = n - offset;
  const bool whole = n > 0 && rest == kAesBlockBytes;
  AesBlock last{};
  for (std::size_t i = 0; i < rest; ++i) {
    last[i] = message[offset + i];
  }
  if (!whole) {
    last[rest] = 0x80;
  }
  const AesBlock& subkey = whole ? k1 : k2;  // the length is public
  for (std::size_t i = 0; i < kAesBlockBytes; ++i) {
    x[i] = static_cast<u8>(x[i] ^ last[i] ^ subkey[i]);
  }
  return cipher.encrypt(x);
}

bool equal_constant_time(std::span<const std::uint8_t> a, std::span<const std::uint8_t> b) {
  if (a.size() != b.size()) {
    return false;
  }
  unsigned difference = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    difference |= static_cast<unsigned>(a[i] ^ b[i]);
  }
  return difference == 0;
}

}  // namespace auv::crypto
