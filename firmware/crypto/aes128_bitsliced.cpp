// AES-128 encryption, bitsliced (aes128_bitsliced.hpp).
//
// The state as eight bit planes: plane i holds bit i of the sixteen state bytes, byte k
// (FIPS 197's column-major order: row k % 4, column k / 4) at bit k. Every step is then
// the same few logic instructions on all sixteen bytes, whatever the data:
//   - SubBytes: the inverse in GF(2^8) computed in the tower field GF(((2^2)^2)^2) (GF(4)
//     with x^2 = x + 1; GF(16) = GF(4)[y] / (y^2 + y + N), N = x; GF(256) = GF(16)[z] /
//     (z^2 + z + L), L = N y), after a change of basis from the AES polynomial basis, and
//     back before the affine map. The change of basis maps the AES field's x to
//     alpha = 0x41 of the tower (a root there of x^8 + x^4 + x^3 + x + 1): column i of
//     kToTower is alpha^i, kFromTower its inverse; the constants were found by search and
//     the S-box they give is checked for all 256 inputs in tests/crypto.
//   - ShiftRows: a rotation of each row's four bits inside a plane.
//   - MixColumns: rotations of each column's four bits, and xtime across planes.
#include "firmware/crypto/aes128_bitsliced.hpp"

#include <cstddef>
#include <utility>

namespace auv::crypto::bitsliced {
namespace {

using u32 = std::uint32_t;
using u64 = std::uint64_t;

// ---- GF(4), GF(16), GF(256) on planes --------------------------------------------------

struct G4 {
  u32 hi;  ///< coefficient of x
  u32 lo;
};
struct G16 {
  G4 hi;  ///< coefficient of y
  G4 lo;
};

G4 operator^(G4 a, G4 b) {
  return {a.hi ^ b.hi, a.lo ^ b.lo};
}
G16 operator^(G16 a, G16 b) {
  return {a.hi ^ b.hi, a.lo ^ b.lo};
}

/// a * b in GF(4): (a1 x + a0)(b1 x + b0) with x^2 = x + 1.
[[gnu::always_inline]] inline G4 mul4(G4 a, G4 b) {
  const u32 t = a.hi & b.hi;
  return {t ^ (a.hi & b.lo) ^ (a.lo & b.hi), t ^ (a.lo & b.lo)};
}
/// a^2 in GF(4), which is also a^-1 (0 stays 0).
[[gnu::always_inline]] inline G4 square4(G4 a) {
  return {a.hi, a.hi ^ a.lo};
}
/// N a, N = x.
[[gnu::always_inline]] inline G4 times_n(G4 a) {
  return {a.hi ^ a.lo, a.hi};
}

/// a * b in GF(16): y^2 = y + N; Karatsuba, three GF(4) products.
[[gnu::always_inline]] inline G16 mul16(G16 a, G16 b) {
  const G4 high = mul4(a.hi, b.hi);
  const G4 low = mul4(a.lo, b.lo);
  const G4 cross = mul4(a.hi ^ a.lo, b.hi ^ b.lo);
  return {cross ^ low, times_n(high) ^ low};
}
[[gnu::always_inline]] inline G16 square16(G16 a) {
  const G4 h = square4(a.hi);
  return {h, times_n(h) ^ square4(a.lo)};
}
/// L a, L = N y.
[[gnu::always_inline]] inline G16 times_l(G16 a) {
  return {times_n(a.hi ^ a.lo), times_n(times_n(a.hi))};
}
/// a^-1 in GF(16) (0 stays 0): over GF(4), with d = N ah^2 + ah al + al^2.
[[gnu::always_inline]] inline G16 inverse16(G16 a) {
  const G4 d = times_n(square4(a.hi)) ^ mul4(a.hi, a.lo) ^ square4(a.lo);
  const G4 d_inverse = square4(d);
  return {mul4(a.hi, d_inverse), mul4(a.hi ^ a.lo, d_inverse)};
}
/// a^-1 in GF(256) (0 stays 0): over GF(16), with d = L ah^2 + ah al + al^2.
void inverse256(const u32 (&t)[8], u32 (&out)[8]) {
  // Tower bits: 7..4 the coefficient of z, each GF(16) as (GF(4) of y: bits 3..2, rest).
  const G16 ah{{t[7], t[6]}, {t[5], t[4]}};
  const G16 al{{t[3], t[2]}, {t[1], t[0]}};
  const G16 d = times_l(square16(ah)) ^ mul16(ah, al) ^ square16(al);
  const G16 d_inverse = inverse16(d);
  const G16 h = mul16(ah, d_inverse);
  const G16 l = mul16(ah ^ al, d_inverse);
  out[7] = h.hi.hi;
  out[6] = h.hi.lo;
  out[5] = h.lo.hi;
  out[4] = h.lo.lo;
  out[3] = l.hi.hi;
  out[2] = l.hi.lo;
  out[1] = l.lo.hi;
  out[0] = l.lo.lo;
}

// The change of basis, AES polynomial basis <-> tower: column i (the image of bit i).
constexpr std::array<std::uint8_t, 8> kToTower{0x01, 0x41, 0x66, 0x6c, 0x56, 0x9a, 0x58, 0xc4};
constexpr std::array<std::uint8_t, 8> kFromTower{0x01, 0xbc, 0x5c, 0xb0, 0xf3, 0xe7, 0x03, 0xdf};

/// Row j of a matrix given by columns: bit i set when column i has bit j.
constexpr std::uint8_t row_of(const std::array<std::uint8_t, 8>& columns, std::size_t j) {
  unsigned row = 0;
  for (std::size_t i = 0; i < 8; ++i) {
    row |= ((columns[i] >> j) & 1u) << i;
  }
  return static_cast<std::uint8_t>(row);
}

/// The xor of the input planes a (compile-time) row selects: straight-line code.
template <std::uint8_t Row, std::size_t... I>
u32 select_xor(const u32 (&in)[8], std::index_sequence<I...> /*planes*/) {
  return ((((Row >> I) & 1u) != 0 ? in[I] : 0u) ^ ...);
}

/// out = matrix * in over GF(2).
template <const std::array<std::uint8_t, 8>& Columns, std::size_t... J>
void change_basis(const u32 (&in)[8], u32 (&out)[8], std::index_sequence<J...> /*rows*/) {
  ((out[J] = select_xor<row_of(Columns, J)>(in, std::make_index_sequence<8>{})), ...);
}

constexpr u32 kAllBytes = 0xFFFFu;

void sub_bytes(u32 (&s)[8]) {
  u32 t[8];
  u32 inverse[8];
  u32 u[8];
  change_basis<kToTower>(s, t, std::make_index_sequence<8>{});
  inverse256(t, inverse);
  change_basis<kFromTower>(inverse, u, std::make_index_sequence<8>{});
  // The affine map: b_i ^ b_(i+4) ^ b_(i+5) ^ b_(i+6) ^ b_(i+7) ^ c_i, c = 0x63.
  for (std::size_t i = 0; i < 8; ++i) {
    const u32 constant = ((0x63u >> i) & 1u) != 0 ? kAllBytes : 0u;
    s[i] = u[i] ^ u[(i + 4) % 8] ^ u[(i + 5) % 8] ^ u[(i + 6) % 8] ^ u[(i + 7) % 8] ^ constant;
  }
}

/// Row r's bits (r, r + 4, r + 8, r + 12) rotated right by 4 r within the 16-bit plane.
u32 shift_rows_plane(u32 p) {
  const auto rotate = [](u32 x, unsigned n) { return ((x >> n) | (x << (16u - n))) & kAllBytes; };
  return (p & 0x1111u) | rotate(p & 0x2222u, 4) | rotate(p & 0x4444u, 8) | rotate(p & 0x8888u, 12);
}

/// Within each column (nibble), the byte of row r + n at row r.
u32 column_rotate1(u32 p) {
  return ((p >> 1) & 0x7777u) | ((p << 3) & 0x8888u);
}
u32 column_rotate2(u32 p) {
  return ((p >> 2) & 0x3333u) | ((p << 2) & 0xCCCCu);
}
u32 column_rotate3(u32 p) {
  return ((p >> 3) & 0x1111u) | ((p << 1) & 0xEEEEu);
}

void mix_columns(u32 (&s)[8]) {
  // 2 a_r ^ 3 a_(r+1) ^ a_(r+2) ^ a_(r+3) = 2 (a_r ^ a_(r+1)) ^ a_(r+1) ^ a_(r+2) ^ a_(r+3).
  u32 sum[8];  // a_(r+1) ^ a_(r+2) ^ a_(r+3)
  u32 b[8];    // a_r ^ a_(r+1)
  for (std::size_t i = 0; i < 8; ++i) {
    const u32 r1 = column_rotate1(s[i]);
    sum[i] = r1 ^ column_rotate2(s[i]) ^ column_rotate3(s[i]);
    b[i] = s[i] ^ r1;
  }
  // xtime across the planes: times x modulo x^8 + x^4 + x^3 + x + 1.
  const u32 top = b[7];
  s[0] = top ^ sum[0];
  s[1] = b[0] ^ top ^ sum[1];
  s[2] = b[1] ^ sum[2];
  s[3] = b[2] ^ top ^ sum[3];
  s[4] = b[3] ^ top ^ sum[4];
  s[5] = b[4] ^ sum[5];
  s[6] = b[5] ^ sum[6];
  s[7] = b[6] ^ sum[7];
}

/// The 8 x 8 bit matrix of a word transposed (byte j bit i <-> byte i bit j): three
/// exchanges of masked bit groups (an involution).
u64 transpose8x8(u64 x) {
  u64 t = (x ^ (x >> 7)) & 0x00AA00AA00AA00AAull;
  x = x ^ t ^ (t << 7);
  t = (x ^ (x >> 14)) & 0x0000CCCC0000CCCCull;
  x = x ^ t ^ (t << 14);
  t = (x ^ (x >> 28)) & 0x00000000F0F0F0F0ull;
  x = x ^ t ^ (t << 28);
  return x;
}

u64 load_half(const std::uint8_t* bytes) {
  u64 v = 0;
  for (std::size_t i = 0; i < 8; ++i) {
    v |= static_cast<u64>(bytes[i]) << (8 * i);
  }
  return v;
}

}  // namespace

Planes to_planes(std::span<const std::uint8_t, 16> block) {
  const u64 low = transpose8x8(load_half(block.data()));
  const u64 high = transpose8x8(load_half(block.data() + 8));
  Planes p{};
  for (std::size_t i = 0; i < 8; ++i) {
    p[i] = static_cast<u32>((low >> (8 * i)) & 0xFFu) |
           (static_cast<u32>((high >> (8 * i)) & 0xFFu) << 8);
  }
  return p;
}

std::array<std::uint8_t, 16> from_planes(const Planes& p) {
  u64 low = 0;
  u64 high = 0;
  for (std::size_t i = 0; i < 8; ++i) {
    low |= static_cast<u64>(p[i] & 0xFFu) << (8 * i);
    high |= static_cast<u64>((p[i] >> 8) & 0xFFu) << (8 * i);
  }
  low = transpose8x8(low);
  high = transpose8x8(high);
  std::array<std::uint8_t, 16> block{};
  for (std::size_t i = 0; i < 8; ++i) {
    block[i] = static_cast<std::uint8_t>(low >> (8 * i));
    block[i + 8] = static_cast<std::uint8_t>(high >> (8 * i));
  }
  return block;
}

Planes encrypt(const std::array<Planes, 11>& round_keys, const Planes& in) {
  u32 s[8];
  for (std::size_t i = 0; i < 8; ++i) {
    s[i] = in[i] ^ round_keys[0][i];
  }
  for (std::size_t round = 1; round <= 10; ++round) {
    sub_bytes(s);
    for (u32& plane : s) {
      plane = shift_rows_plane(plane);
    }
    if (round < 10) {
      mix_columns(s);
    }
    for (std::size_t i = 0; i < 8; ++i) {
      s[i] ^= round_keys[round][i];
    }
  }
  Planes out{};
  for (std::size_t i = 0; i < 8; ++i) {
    out[i] = s[i];
  }
  return out;
}

std::uint8_t sbox(std::uint8_t x) {
  u32 s[8];
  for (std::size_t i = 0; i < 8; ++i) {
    s[i] = ((x >> i) & 1u) != 0 ? kAllBytes : 0u;
  }
  sub_bytes(s);
  std::uint8_t out = 0;
  for (std::size_t i = 0; i < 8; ++i) {
    out = static_cast<std::uint8_t>(out | ((s[i] & 1u) << i));
  }
  return out;
}

}  // namespace auv::crypto::bitsliced
