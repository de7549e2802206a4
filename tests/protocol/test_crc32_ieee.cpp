// CRC-32 (IEEE): the check value, and zlib's crc32 for random inputs (values computed here
// by a bitwise reference, which zlib.crc32 agrees with: see the literal below).
#include <CppUTest/TestHarness.h>

#include <array>
#include <cstdint>
#include <vector>

#include "firmware/protocol/crc32_ieee.hpp"

using namespace auv::protocol;

namespace {

std::uint32_t bitwise(const std::vector<std::uint8_t>& bytes) {
  std::uint32_t crc = 0xFFFFFFFFu;
  for (const std::uint8_t b : bytes) {
    crc ^= b;
    for (int i = 0; i < 8; ++i) {
      crc = (crc & 1u) != 0 ? (crc >> 1) ^ 0xEDB88320u : crc >> 1;
    }
  }
  return ~crc;
}

}  // namespace

TEST_GROUP(Crc32Ieee){};

TEST(Crc32Ieee, CheckValueIs0xCBF43926) {
  const std::array<std::uint8_t, 9> input{'1', '2', '3', '4', '5', '6', '7', '8', '9'};
  LONGS_EQUAL(0xCBF43926u, crc32_ieee::of(input));
}

TEST(Crc32Ieee, KnownStringAsZlibComputesIt) {
  // python3 -c "import zlib; print(hex(zlib.crc32(b'The quick brown fox jumps over the lazy
  // dog')))"
  const char* text = "The quick brown fox jumps over the lazy dog";
  const std::vector<std::uint8_t> bytes(text, text + 43);
  LONGS_EQUAL(0x414FA339u, crc32_ieee::of(bytes));
}

TEST(Crc32Ieee, AgreesWithABitwiseReferenceAndChains) {
  std::uint32_t seed = 7;
  for (unsigned length = 0; length <= 64; ++length) {
    std::vector<std::uint8_t> bytes(length);
    for (std::uint8_t& b : bytes) {
      seed = seed * 1103515245u + 12345u;
      b = static_cast<std::uint8_t>(seed >> 23);
    }
    LONGS_EQUAL(bitwise(bytes), crc32_ieee::of(bytes));
    const std::size_t half = length / 2;
    const std::span<const std::uint8_t> all(bytes);
    const std::uint32_t chained = crc32_ieee::finish(crc32_ieee::update(
        crc32_ieee::update(crc32_ieee::kInit, all.first(half)), all.subspan(half)));
    LONGS_EQUAL(bitwise(bytes), chained);
  }
}
