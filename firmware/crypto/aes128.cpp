// AES-128, constant time (aes128.hpp).
#include "firmware/crypto/aes128.hpp"

#include <array>

namespace auv::crypto {

namespace {

using u8 = std::uint8_t;
using u64 = std::uint64_t;

// Eight bytes at once (SIMD within a register): the S-box of a whole state is two runs of
// the same data-independent instruction sequence, not sixteen.
constexpr u64 kOnes = 0x0101010101010101ull;
constexpr u64 kLow7 = 0x7f7f7f7f7f7f7f7full;

/// 0xff in each byte whose value is 1, 0x00 where it is 0 (bits: bytes of 0 or 1). A shift
/// and a subtraction, not a multiplication: on a Cortex-M3 a 64-bit multiply (UMULL) ends
/// early for small operands, so its time would tell the secret bytes (255 m = 256 m - m,
/// byte by byte, and modulo 2^64 for the top one).
constexpr u64 spread8(u64 bits) {
  return (bits << 8) - bits;
}

/// x * a for each byte: shift, and reduce by 0x1b where the byte's top bit fell out.
constexpr u64 xtime8(u64 a) {
  return ((a & kLow7) << 1) ^ (spread8((a >> 7) & kOnes) & (kOnes * 0x1bu));
}

/// a * b for each byte pair, in constant time: every step masked, none branched.
u64 mul8(u64 a, u64 b) {
  u64 product = 0;
  for (int i = 0; i < 8; ++i) {
    product ^= a & spread8((b >> i) & kOnes);
    a = xtime8(a);
  }
  return product;
}

/// x^(2i) modulo the AES polynomial for i = 0..7: squaring is linear over GF(2), so x^2
/// of a byte is the xor of these constants for the bits it has set.
constexpr std::array<u64, 8> kSquares = [] {
  std::array<u64, 8> c{};
  u64 power = 1;  // x^(2i)
  for (auto& entry : c) {
    entry = power;
    power = xtime8(xtime8(power)) & 0xffu;
  }
  return c;
}();

/// x^2 for each byte: the constants of its set bits, masked.
u64 square8(u64 x) {
  u64 square = 0;
  for (std::size_t i = 0; i < kSquares.size(); ++i) {
    square ^= spread8((x >> i) & kOnes) & (kOnes * kSquares[i]);
  }
  return square;
}

/// x^254 = x^-1 for each byte (0 stays 0): an addition chain of 4 multiplications and 7
/// squarings (a squaring is a third of a multiplication's work).
u64 inverse8(u64 x) {
  const u64 x2 = square8(x);
  const u64 x3 = mul8(x2, x);
  const u64 x12 = square8(square8(x3));
  const u64 x15 = mul8(x12, x3);
  const u64 x240 = square8(square8(square8(square8(x15))));
  const u64 x252 = mul8(x240, x12);
  return mul8(x252, x2);
}

/// Each byte rotated left by n (1..7).
constexpr u64 rotl8x8(u64 x, int n) {
  const u64 high = kOnes * ((0xffu << n) & 0xffu);  // the bits that stay in their byte
  const u64 low = kOnes * (0xffu >> (8 - n));       // the bits that wrap around
  return ((x << n) & high) | ((x >> (8 - n)) & low);
}

u64 sbox8(u64 x) {
  const u64 b = inverse8(x);
  return b ^ rotl8x8(b, 1) ^ rotl8x8(b, 2) ^ rotl8x8(b, 3) ^ rotl8x8(b, 4) ^ (kOnes * 0x63u);
}

u64 inverse_sbox8(u64 x) {
  return inverse8(rotl8x8(x, 1) ^ rotl8x8(x, 3) ^ rotl8x8(x, 6) ^ (kOnes * 0x05u));
}

u64 load8(const u8* bytes) {
  u64 v = 0;
  for (int i = 0; i < 8; ++i) {
    v |= static_cast<u64>(bytes[i]) << (8 * i);
  }
  return v;
}

void store8(u64 v, u8* bytes) {
  for (int i = 0; i < 8; ++i) {
    bytes[i] = static_cast<u8>(v >> (8 * i));
  }
}

constexpr u8 xtime(u8 a) {
  return static_cast<u8>(xtime8(a));
}

using State = AesBlock;

void add_round_key(State& s, const u8* round_key) {
  for (std::size_t i = 0; i < kAesBlockBytes; ++i) {
    s[i] = static_cast<u8>(s[i] ^ round_key[i]);
  }
}

void inverse_sub_bytes(State& s) {
  store8(inverse_sbox8(load8(&s[0])), &s[0]);
  store8(inverse_sbox8(load8(&s[8])), &s[8]);
}

// The state is column-major, as FIPS 197 lays the input out: s[row + 4 * column]. (The
// forward round runs on bit planes: aes128_bitsliced.cpp.)
void inverse_shift_rows(State& s) {
  const State t = s;
  for (std::size_t r = 1; r < 4; ++r) {
    for (std::size_t c = 0; c < 4; ++c) {
      s[r + 4 * ((c + r) % 4)] = t[r + 4 * c];
    }
  }
}

void inverse_mix_columns(State& s) {
  for (std::size_t c = 0; c < 4; ++c) {
    u8* col = &s[4 * c];
    // With 9 = 8 + 1, 11 = 8 + 2 + 1, 13 = 8 + 4 + 1, 14 = 8 + 4 + 2 (public constants):
    // 2a, 4a and 8a of each byte by xtime, then sums.
    std::array<u8, 4> a{col[0], col[1], col[2], col[3]};
    std::array<u8, 4> a2{}, a4{}, a8{};
    for (std::size_t i = 0; i < 4; ++i) {
      a2[i] = xtime(a[i]);
      a4[i] = xtime(a2[i]);
      a8[i] = xtime(a4[i]);
    }
    const auto m9 = [&](std::size_t i) { return static_cast<u8>(a8[i] ^ a[i]); };
    const auto m11 = [&](std::size_t i) { return static_cast<u8>(a8[i] ^ a2[i] ^ a[i]); };
    const auto m13 = [&](std::size_t i) { return static_cast<u8>(a8[i] ^ a4[i] ^ a[i]); };
    const auto m14 = [&](std::size_t i) { return static_cast<u8>(a8[i] ^ a4[i] ^ a2[i]); };
    col[0] = static_cast<u8>(m14(0) ^ m11(1) ^ m13(2) ^ m9(3));
    col[1] = static_cast<u8>(m9(0) ^ m14(1) ^ m11(2) ^ m13(3));
    col[2] = static_cast<u8>(m13(0) ^ m9(1) ^ m14(2) ^ m11(3));
    col[3] = static_cast<u8>(m11(0) ^ m13(1) ^ m9(2) ^ m14(3));
  }
}

}  // namespace

u8 gf256_mul(u8 a, u8 b) {
  return static_cast<u8>(mul8(a, b));
}

u8 aes_sbox(u8 x) {
  return static_cast<u8>(sbox8(x) & 0xffu);
}

u8 aes_inverse_sbox(u8 x) {
  return static_cast<u8>(inverse_sbox8(x) & 0xffu);
}

Aes128::Aes128(std::span<const std::uint8_t, kAes128KeyBytes> key) {
  for (std::size_t i = 0; i < kAes128KeyBytes; ++i) {
    round_keys_[i] = key[i];
  }
  u8 rcon = 0x01;
  constexpr std::size_t kWords = 4 * static_cast<std::size_t>(kRounds + 1);
  for (std::size_t i = 4; i < kWords; ++i) {  // words w[i], 4 bytes each
    std::array<u8, 4> temp{round_keys_[4 * i - 4], round_keys_[4 * i - 3], round_keys_[4 * i - 2],
                           round_keys_[4 * i - 1]};
    if (i % 4 == 0) {  // SubWord(RotWord(temp)) ^ Rcon[i / 4], the four S-boxes at once
      const u64 rotated = static_cast<u64>(temp[1]) | static_cast<u64>(temp[2]) << 8 |
                          static_cast<u64>(temp[3]) << 16 | static_cast<u64>(temp[0]) << 24;
      const u64 substituted = sbox8(rotated);
      for (std::size_t j = 0; j < 4; ++j) {
        temp[j] = static_cast<u8>(substituted >> (8 * j));
      }
      temp[0] = static_cast<u8>(temp[0] ^ rcon);
      rcon = xtime(rcon);
    }
    for (std::size_t j = 0; j < 4; ++j) {
      round_keys_[4 * i + j] = static_cast<u8>(round_keys_[4 * i + j - 16] ^ temp[j]);
    }
  }
  for (std::size_t r = 0; r <= static_cast<std::size_t>(kRounds); ++r) {
    round_key_planes_[r] = bitsliced::to_planes(std::span<const std::uint8_t, kAesBlockBytes>(
        &round_keys_[kAesBlockBytes * r], kAesBlockBytes));
  }
}

AesBlock Aes128::encrypt(std::span<const std::uint8_t, kAesBlockBytes> in) const {
  return bitsliced::from_planes(bitsliced::encrypt(round_key_planes_, bitsliced::to_planes(in)));
}

AesBlock Aes128::decrypt(std::span<const std::uint8_t, kAesBlockBytes> in) const {
  State s{};
  for (std::size_t i = 0; i < kAesBlockBytes; ++i) {
    s[i] = in[i];
  }
  add_round_key(s, &round_keys_[kAesBlockBytes * kRounds]);
  for (int round = kRounds - 1; round >= 0; --round) {
    inverse_shift_rows(s);
    inverse_sub_bytes(s);
    add_round_key(s, &round_keys_[kAesBlockBytes * static_cast<std::size_t>(round)]);
    if (round > 0) {
      inverse_mix_columns(s);
    }
  }
  return s;
}

}  // namespace auv::crypto
