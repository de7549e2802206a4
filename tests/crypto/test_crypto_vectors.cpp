// firmware/crypto against the published vectors: FIPS 197 (AES-128), RFC 4493 (AES-CMAC),
// RFC 3394 (AES key wrap), and the properties a bus receiver relies on.
#include <CppUTest/TestHarness.h>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "firmware/crypto/aes128.hpp"
#include "firmware/crypto/cmac.hpp"
#include "firmware/crypto/key_wrap.hpp"

using namespace auv::crypto;

namespace {

std::vector<std::uint8_t> hex(const std::string& text) {
  std::vector<std::uint8_t> bytes;
  std::string digits;
  for (char c : text) {
    if (c != ' ') {
      digits += c;
    }
  }
  for (std::size_t i = 0; i + 1 < digits.size(); i += 2) {
    bytes.push_back(static_cast<std::uint8_t>(std::stoul(digits.substr(i, 2), nullptr, 16)));
  }
  return bytes;
}

template <std::size_t N>
std::array<std::uint8_t, N> arr(const std::string& text) {
  const std::vector<std::uint8_t> v = hex(text);
  CHECK_EQUAL(N, v.size());
  std::array<std::uint8_t, N> a{};
  for (std::size_t i = 0; i < N; ++i) {
    a[i] = v[i];
  }
  return a;
}

template <typename A, typename B>
void check_bytes(const A& expected, const B& actual) {
  CHECK_EQUAL(expected.size(), actual.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    CHECK_EQUAL(unsigned(expected[i]), unsigned(actual[i]));
  }
}

const Aes128Key kRfc4493Key = arr<16>("2b7e1516 28aed2a6 abf71588 09cf4f3c");
const std::string kRfc4493Message =
    "6bc1bee2 2e409f96 e93d7e11 7393172a ae2d8a57 1e03ac9c 9eb76fac 45af8e51 "
    "30c81c46 a35ce411 e5fbc119 1a0a52ef f69f2445 df4f9b17 ad2b417b e66c3710";

}  // namespace

TEST_GROUP(Aes128){};

TEST(Aes128, SboxIsTheInverseFollowedByTheAffineMap) {
  CHECK_EQUAL(0x63u, unsigned(aes_sbox(0x00)));
  CHECK_EQUAL(0x7cu, unsigned(aes_sbox(0x01)));
  CHECK_EQUAL(0xedu, unsigned(aes_sbox(0x53)));  // FIPS 197 section 5.1.1's example
  CHECK_EQUAL(0x16u, unsigned(aes_sbox(0xff)));
  std::array<int, 256> seen{};
  for (unsigned x = 0; x < 256; ++x) {
    const auto s = aes_sbox(static_cast<std::uint8_t>(x));
    ++seen[s];
    CHECK_EQUAL(x, unsigned(aes_inverse_sbox(s)));
  }
  for (int count : seen) {
    CHECK_EQUAL(1, count);  // a permutation
  }
  CHECK_EQUAL(0xc1u, unsigned(gf256_mul(0x57, 0x83)));  // FIPS 197 section 4.2
}

TEST(Aes128, TheBitslicedTowerFieldSboxEqualsTheComputedOneForAll256Inputs) {
  for (unsigned x = 0; x < 256; ++x) {
    CHECK_EQUAL(unsigned(aes_sbox(static_cast<std::uint8_t>(x))),
                unsigned(bitsliced::sbox(static_cast<std::uint8_t>(x))));
  }
}

TEST(Aes128, BitPlanesHoldBitIOfByteKAtBitKAndGoBackUnchanged) {
  std::array<std::uint8_t, 16> block{};
  for (std::size_t k = 0; k < 16; ++k) {
    block[k] = static_cast<std::uint8_t>(0x3Bu * (k + 1));
  }
  const bitsliced::Planes p = bitsliced::to_planes(block);
  for (std::size_t i = 0; i < 8; ++i) {
    for (std::size_t k = 0; k < 16; ++k) {
      CHECK_EQUAL((block[k] >> i) & 1u, (p[i] >> k) & 1u);
    }
    CHECK_EQUAL(0u, p[i] >> 16);
  }
  check_bytes(block, bitsliced::from_planes(p));
}

TEST(Aes128, Fips197AppendixBAndC1) {
  const Aes128 b(arr<16>("2b7e151628aed2a6abf7158809cf4f3c"));
  check_bytes(arr<16>("3925841d02dc09fbdc118597196a0b32"),
              b.encrypt(arr<16>("3243f6a8885a308d313198a2e0370734")));
  const Aes128 c(arr<16>("000102030405060708090a0b0c0d0e0f"));
  const AesBlock plain = arr<16>("00112233445566778899aabbccddeeff");
  const AesBlock cipher = c.encrypt(plain);
  check_bytes(arr<16>("69c4e0d86a7b0430d8cdb78070b4c55a"), cipher);
  check_bytes(plain, c.decrypt(cipher));
}

TEST_GROUP(AesCmac){};

TEST(AesCmac, Rfc4493Examples1To4) {
  const CmacKey aes(kRfc4493Key);
  const std::vector<std::uint8_t> m = hex(kRfc4493Message);
  const std::span<const std::uint8_t> all(m);
  check_bytes(arr<16>("bb1d6929 e9593728 7fa37d12 9b756746"), aes_cmac(aes, all.first(0)));
  check_bytes(arr<16>("070a16b4 6b4d4144 f79bdd9d d04a287c"), aes_cmac(aes, all.first(16)));
  check_bytes(arr<16>("dfa66747 de9ae630 30ca3261 1497c827"), aes_cmac(aes, all.first(40)));
  check_bytes(arr<16>("51f0bebf 7e3b9d92 fc497417 79363cfe"), aes_cmac(aes, all.first(64)));
}

TEST(AesCmac, EveryFlippedBitOfTheMessageChangesATruncatedTag) {
  // What a receiver checks: a 24-bit truncation of the tag (issue 13's minimum) over a
  // frame-sized message; any single flipped bit must change it.
  const CmacKey aes(kRfc4493Key);
  std::vector<std::uint8_t> m = hex(kRfc4493Message);
  m.resize(12);
  const AesBlock tag = aes_cmac(aes, m);
  for (std::size_t bit = 0; bit < 8 * m.size(); ++bit) {
    m[bit / 8] = static_cast<std::uint8_t>(m[bit / 8] ^ (1u << (bit % 8)));
    const AesBlock other = aes_cmac(aes, m);
    CHECK_FALSE(equal_constant_time(std::span(tag).first(3), std::span(other).first(3)));
    m[bit / 8] = static_cast<std::uint8_t>(m[bit / 8] ^ (1u << (bit % 8)));
  }
}

TEST(AesCmac, Rfc4493SubkeysK1AndK2) {
  const CmacKey key(kRfc4493Key);
  check_bytes(arr<16>("fbeed618 35713366 7c85e08f 7236a8de"), key.k1());
  check_bytes(arr<16>("f7ddac30 6ae266cc f90bc11e e46d513b"), key.k2());
}

TEST(AesCmac, AStreamInAnyPiecesGivesTheOneShotTag) {
  // Every split of every prefix of the RFC's 64 bytes into three pieces, and the RFC's own
  // four tags through the stream one byte at a time.
  const CmacKey key(kRfc4493Key);
  const std::vector<std::uint8_t> m = hex(kRfc4493Message);
  const std::span<const std::uint8_t> all(m);
  for (std::size_t n = 0; n <= all.size(); ++n) {
    const AesBlock expected = aes_cmac(key, all.first(n));
    for (std::size_t a = 0; a <= n; ++a) {
      for (std::size_t b = a; b <= n; b += 5) {
        CmacStream stream(key);
        stream.absorb(all.subspan(0, a));
        stream.absorb(all.subspan(a, b - a));
        stream.absorb(all.subspan(b, n - b));
        check_bytes(expected, stream.finish());
      }
    }
  }
  CmacStream bytewise(key);
  for (std::size_t i = 0; i < 40; ++i) {
    bytewise.absorb(all.subspan(i, 1));
  }
  check_bytes(arr<16>("dfa66747 de9ae630 30ca3261 1497c827"), bytewise.finish());
}

TEST(AesCmac, ACopyOfAStreamGoesOnFromTheSamePrefixAndFinishLeavesItUnchanged) {
  const CmacKey key(kRfc4493Key);
  const std::vector<std::uint8_t> m = hex(kRfc4493Message);
  const std::span<const std::uint8_t> all(m);
  CmacStream prefix(key);
  prefix.absorb(all.first(20));
  const AesBlock at20 = prefix.finish();
  CmacStream branch = prefix;
  branch.absorb(all.subspan(20, 20));
  check_bytes(aes_cmac(key, all.first(40)), branch.finish());
  check_bytes(at20, prefix.finish());
  check_bytes(aes_cmac(key, all.first(20)), at20);
  prefix.absorb(all.subspan(20, 44));
  check_bytes(arr<16>("51f0bebf 7e3b9d92 fc497417 79363cfe"), prefix.finish());
}

TEST(AesCmac, ConstantTimeComparisonComparesEveryByteAndTheLength) {
  const std::array<std::uint8_t, 4> a{1, 2, 3, 4};
  std::array<std::uint8_t, 4> b = a;
  CHECK_TRUE(equal_constant_time(a, b));
  b[3] = 5;
  CHECK_FALSE(equal_constant_time(a, b));
  b = a;
  b[0] = 0;
  CHECK_FALSE(equal_constant_time(a, b));
  CHECK_FALSE(equal_constant_time(a, std::span(b).first(3)));
}

TEST_GROUP(AesKeyWrap){};

TEST(AesKeyWrap, Rfc3394Section4Point1AndBack) {
  const Aes128 kek(arr<16>("000102030405060708090A0B0C0D0E0F"));
  const auto key = arr<16>("00112233445566778899AABBCCDDEEFF");
  std::array<std::uint8_t, 24> wrapped{};
  CHECK(aes_key_wrap(kek, key, wrapped) == KeyWrapStatus::kOk);
  check_bytes(arr<24>("1FA68B0A8112B447 AEF34BD8FB5A7B82 9D3E862371D2CFE5"), wrapped);
  std::array<std::uint8_t, 16> unwrapped{};
  CHECK(aes_key_unwrap(kek, wrapped, unwrapped) == KeyWrapStatus::kOk);
  check_bytes(key, unwrapped);
}

TEST(AesKeyWrap, AChangedByteOrTheWrongKekIsRefusedAndLeavesNothing) {
  const Aes128 kek(arr<16>("000102030405060708090A0B0C0D0E0F"));
  const Aes128 other(arr<16>("000102030405060708090A0B0C0D0E0E"));
  auto wrapped = arr<24>("1FA68B0A8112B447 AEF34BD8FB5A7B82 9D3E862371D2CFE5");
  std::array<std::uint8_t, 16> key{};
  key.fill(0x55);
  CHECK(aes_key_unwrap(other, wrapped, key) == KeyWrapStatus::kIntegrity);
  for (auto b : key) {
    CHECK_EQUAL(0u, unsigned(b));
  }
  for (std::size_t i = 0; i < wrapped.size(); ++i) {
    wrapped[i] = static_cast<std::uint8_t>(wrapped[i] ^ 0x01);
    CHECK(aes_key_unwrap(kek, wrapped, key) == KeyWrapStatus::kIntegrity);
    wrapped[i] = static_cast<std::uint8_t>(wrapped[i] ^ 0x01);
  }
}

TEST(AesKeyWrap, LengthsOutsideTwoToFourBlocksAreRefused) {
  const Aes128 kek(arr<16>("000102030405060708090A0B0C0D0E0F"));
  std::array<std::uint8_t, 8> one{};
  std::array<std::uint8_t, 16> out16{};
  CHECK(aes_key_wrap(kek, one, out16) == KeyWrapStatus::kBadLength);
  std::array<std::uint8_t, 40> five{};
  std::array<std::uint8_t, 48> out48{};
  CHECK(aes_key_wrap(kek, five, out48) == KeyWrapStatus::kBadLength);
  std::array<std::uint8_t, 16> key{};
  std::array<std::uint8_t, 23> odd{};
  CHECK(aes_key_wrap(kek, key, odd) == KeyWrapStatus::kBadLength);
  std::array<std::uint8_t, 15> short_key{};
  std::array<std::uint8_t, 24> wrapped{};
  CHECK(aes_key_unwrap(kek, wrapped, short_key) == KeyWrapStatus::kBadLength);
}
