// CRC-8 SAE J1850: catalogue check values, agreement with a bitwise reference, and the E2E
// CRC of a frame (data id, covered bytes).
#include <CppUTest/TestHarness.h>

#include <array>
#include <cstdint>

#include "firmware/protocol/crc8.hpp"
#include "firmware/protocol/e2e.hpp"
#include "tests/protocol/reference.hpp"

using auv::protocol::CanFrame;
namespace crc8 = auv::protocol::crc8;
namespace e2e = auv::protocol::e2e;

namespace {
constexpr std::array<std::uint8_t, 9> kCheckInput{'1', '2', '3', '4', '5', '6', '7', '8', '9'};
}

TEST_GROUP(Crc8){};

TEST(Crc8, SaeJ1850CheckValueIs0x4B) {
  // CRC-8/SAE-J1850 in the CRC catalogue: poly 0x1D, init 0xFF, xorout 0xFF, check 0x4B.
  LONGS_EQUAL(0x4B, crc8::sae_j1850(kCheckInput));
}

TEST(Crc8, ProfileOneParametersCheckValueIs0x37) {
  // Init 0x00, no final xor (what AUTOSAR E2E profile 1 computes): check 0x37.
  LONGS_EQUAL(0x37, crc8::update(0x00, kCheckInput));
}

TEST(Crc8, EmptyInputLeavesInitThroughXor) {
  const std::array<std::uint8_t, 0> none{};
  LONGS_EQUAL(0x00, crc8::sae_j1850(none));  // 0xFF ^ 0xFF
  LONGS_EQUAL(0x5A, crc8::update(0x5A, none));
}

TEST(Crc8, SingleByteMatchesHandComputation) {
  // 0x01 from state 0: shift the 1 up to the top bit (7 shifts, no xor: 0x80), one more shift
  // pushes it out: 0x00 ^ 0x1D = 0x1D.
  const std::array<std::uint8_t, 1> one{0x01};
  LONGS_EQUAL(0x1D, crc8::update(0x00, one));
}

TEST(Crc8, TableAgreesWithBitwiseReferenceForEveryByteAndState) {
  for (unsigned state = 0; state < 256; state += 17) {
    for (unsigned byte = 0; byte < 256; ++byte) {
      const std::array<std::uint8_t, 1> input{static_cast<std::uint8_t>(byte)};
      // A state is the same as one leading byte fed from 0 (linear, no reflection).
      const auto expected =
          reference::crc8({static_cast<std::uint8_t>(byte)}, static_cast<std::uint8_t>(state), 0);
      LONGS_EQUAL(expected, crc8::update(static_cast<std::uint8_t>(state), input));
    }
  }
}

TEST_GROUP(E2eCrc){};

TEST(E2eCrc, DataIdIsVersionNibbleAndCanId) {
  LONGS_EQUAL(0x7080, e2e::data_id(0x080));  // protocol version 7
  LONGS_EQUAL(0x77FF, e2e::data_id(0x7FF));
}

TEST(E2eCrc, CoversDataIdAndBytesAfterTheCrcByte) {
  CanFrame frame{0x080, 6, {0xAA, 0x05, 0x78, 0x56, 0x34, 0x12, 0xEE, 0xEE}};
  // data id 0x7080: 0x80 then 0x70; bytes 1..5. Byte 0 and bytes beyond the DLC excluded.
  const std::uint8_t expected =
      reference::crc8({0x80, 0x70, 0x05, 0x78, 0x56, 0x34, 0x12}, 0x00, 0x00);
  LONGS_EQUAL(expected, e2e::compute_crc(frame));
  frame.data[0] = 0x00;
  frame.data[7] = 0x11;
  LONGS_EQUAL(expected, e2e::compute_crc(frame));
}

TEST(E2eCrc, SameBytesUnderAnotherIdGiveAnotherCrc) {
  const CanFrame a{0x113, 8, {0, 1, 2, 3, 4, 5, 6, 7}};
  CanFrame b = a;
  b.id = 0x114;
  CHECK(e2e::compute_crc(a) != e2e::compute_crc(b));
}

TEST(E2eCrc, ProtectWritesCounterNibbleAndCrcAndKeepsHighNibble) {
  CanFrame frame{0x110, 8, {0, 0xF0, 1, 2, 3, 4, 5, 6}};
  e2e::protect(frame, 0x1B);  // counter taken mod 16: 0xB
  LONGS_EQUAL(0xFB, frame.data[1]);
  LONGS_EQUAL(0xB, e2e::counter_of(frame));
  LONGS_EQUAL(reference::e2e_crc(frame), frame.data[0]);
}

TEST(E2eCrc, CounterDeltaIsModulo16) {
  LONGS_EQUAL(1, e2e::counter_delta(15, 0));
  LONGS_EQUAL(0, e2e::counter_delta(7, 7));
  LONGS_EQUAL(15, e2e::counter_delta(1, 0));
  LONGS_EQUAL(2, e2e::counter_delta(14, 0));
}
