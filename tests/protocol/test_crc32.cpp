// CRC-32P4: the AUTOSAR check value, agreement with a bitwise reference (the seals' tags
// are in test_seal_tag.cpp).
#include <CppUTest/TestHarness.h>

#include <array>
#include <cstdint>

#include "firmware/protocol/crc32.hpp"
#include "tests/protocol/reference.hpp"

using namespace auv::protocol;

namespace {
constexpr std::array<std::uint8_t, 9> kCheckInput{'1', '2', '3', '4', '5', '6', '7', '8', '9'};
}

TEST_GROUP(Crc32){};

TEST(Crc32, P4CheckValueIs0x1697D06A) {
  // AUTOSAR SWS CRC Library, CRC32P4: poly 0xF4ACFB13, check("123456789") = 0x1697D06A.
  LONGS_EQUAL(0x1697D06Au, crc32::p4(kCheckInput));
  LONGS_EQUAL(0x1697D06Au, reference::crc32p4(kCheckInput.data(), 9));
}

TEST(Crc32, EmptyInputIsInitThroughXor) {
  const std::array<std::uint8_t, 0> none{};
  LONGS_EQUAL(0x00000000u, crc32::p4(none));
}

TEST(Crc32, BothTablesAgreeWithBitwiseReference) {
  std::uint32_t seed = 99;
  for (unsigned length = 1; length <= 12; ++length) {
    std::array<std::uint8_t, 12> bytes{};
    for (unsigned i = 0; i < length; ++i) {
      seed = seed * 1103515245u + 12345u;
      bytes[i] = static_cast<std::uint8_t>(seed >> 23);
    }
    const std::span<const std::uint8_t> input = std::span<const std::uint8_t>(bytes).first(length);
    const std::uint32_t expected = reference::crc32p4(bytes.data(), length);
    LONGS_EQUAL(expected, crc32::p4(input));
    LONGS_EQUAL(expected, crc32::finish(crc32::update_bytewise(crc32::kInit, input)));
    LONGS_EQUAL(expected, crc32::finish(crc32::update_nibblewise(crc32::kInit, input)));
  }
}

TEST(Crc32, UpdateChainsLikeOneCall) {
  const std::span<const std::uint8_t> all(kCheckInput);
  const std::uint32_t chained =
      crc32::finish(crc32::update(crc32::update(crc32::kInit, all.first(4)), all.subspan(4)));
  LONGS_EQUAL(crc32::p4(all), chained);
}
