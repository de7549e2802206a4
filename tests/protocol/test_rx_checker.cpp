// Receive-side checker: what it accepts, each rejection kind and its counter, and how the
// counter sequence recovers. None of it is fatal: every call returns a status.
#include <CppUTest/TestHarness.h>

#include <cstdint>

#include "firmware/protocol/bits.hpp"
#include "firmware/protocol/codec.hpp"
#include "firmware/protocol/e2e.hpp"
#include "firmware/protocol/messages.hpp"
#include "firmware/protocol/rx_checker.hpp"
#include "tests/protocol/reference.hpp"
#include "tests/protocol/test_support.hpp"

using namespace auv::protocol;

namespace {

CanFrame sync_frame(std::uint8_t counter, std::uint32_t tick = 0) {
  Sync sync;
  sync.tick = tick;
  return encode(sync, counter).frame;
}

/// A frame of id/dlc with the given payload word and a correct E2E header.
CanFrame sealed(std::uint16_t id, std::uint8_t dlc, std::uint64_t word, std::uint8_t counter) {
  CanFrame frame{id, dlc, {}};
  for (unsigned i = 0; i < 8; ++i) {
    frame.data[i] = static_cast<std::uint8_t>(word >> (8 * i));
  }
  frame.data[1] = static_cast<std::uint8_t>((frame.data[1] & 0xF0) | counter);
  frame.data[0] = reference::e2e_crc(frame);
  return frame;
}

}  // namespace

TEST_GROUP(RxChecker) {
  RxChecker checker;
};

TEST(RxChecker, AcceptsTheFirstFrameWhateverItsCounter) {
  CHECK_EQUAL(RxStatus::kOk, checker.check(sync_frame(11)));
  LONGS_EQUAL(1, checker.counters().accepted);
  LONGS_EQUAL(0, checker.counters().rejected());
}

TEST(RxChecker, CounterWrapsFrom15To0) {
  for (unsigned i = 0; i < 40; ++i) {
    CHECK_EQUAL(RxStatus::kOk, checker.check(sync_frame(static_cast<std::uint8_t>(i % 16))));
  }
  LONGS_EQUAL(40, checker.counters().accepted);
  LONGS_EQUAL(0, checker.counters().rejected());
}

TEST(RxChecker, RejectsARepeatedCounterAndCountsIt) {
  CHECK_EQUAL(RxStatus::kOk, checker.check(sync_frame(3, 100)));
  CHECK_EQUAL(RxStatus::kRepeatedCounter, checker.check(sync_frame(3, 101)));
  LONGS_EQUAL(1, checker.counters().repeated_counter);
  // The repeat left the reference at 3: 4 is next.
  CHECK_EQUAL(RxStatus::kOk, checker.check(sync_frame(4)));
  LONGS_EQUAL(2, checker.counters().accepted);
}

TEST(RxChecker, RejectsASkippedCounterCountsItAndResynchronises) {
  CHECK_EQUAL(RxStatus::kOk, checker.check(sync_frame(14)));
  CHECK_EQUAL(RxStatus::kSkippedCounter, checker.check(sync_frame(0)));  // 15 was lost
  LONGS_EQUAL(1, checker.counters().skipped_counter);
  CHECK_EQUAL(RxStatus::kOk, checker.check(sync_frame(1)));
  // A jump backwards (here by 15, i.e. -1) is also a gap, not a repeat.
  CHECK_EQUAL(RxStatus::kSkippedCounter, checker.check(sync_frame(0)));
  LONGS_EQUAL(2, checker.counters().skipped_counter);
  LONGS_EQUAL(2, checker.counters().accepted);
}

TEST(RxChecker, RejectsAWrongDlcAndCountsIt) {
  CanFrame frame = encode(NavPosition{}, 0).frame;
  frame.dlc = 7;
  CHECK_EQUAL(RxStatus::kWrongDlc, checker.check(frame));
  frame.dlc = 0;
  CHECK_EQUAL(RxStatus::kWrongDlc, checker.check(frame));
  frame.dlc = 15;  // a DLC code above 8 from a broken driver
  CHECK_EQUAL(RxStatus::kWrongDlc, checker.check(frame));
  LONGS_EQUAL(3, checker.counters().wrong_dlc);
  LONGS_EQUAL(0, checker.counters().accepted);
}

TEST(RxChecker, RejectsABadCrcAndCountsIt) {
  CanFrame frame = encode(NavBodyRates{}, 2).frame;
  frame.data[5] ^= 0x20;  // one payload bit
  CHECK_EQUAL(RxStatus::kBadCrc, checker.check(frame));
  frame = encode(NavBodyRates{}, 2).frame;
  frame.data[0] ^= 0x01;  // the CRC byte itself
  CHECK_EQUAL(RxStatus::kBadCrc, checker.check(frame));
  frame = encode(NavBodyRates{}, 2).frame;
  frame.data[1] ^= 0x01;  // the counter
  CHECK_EQUAL(RxStatus::kBadCrc, checker.check(frame));
  LONGS_EQUAL(3, checker.counters().bad_crc);
}

TEST(RxChecker, AFrameUnderAnotherIdFailsTheCrc) {
  // Same DLC, valid-looking payload, but the data id in the CRC differs (masquerade).
  CanFrame frame = encode(NavBodyVelocity{}, 0).frame;
  frame.id = ids::kNavBodyRates;
  CHECK_EQUAL(RxStatus::kBadCrc, checker.check(frame));
  LONGS_EQUAL(1, checker.counters().bad_crc);
}

TEST(RxChecker, ABadCrcDoesNotAdvanceTheSequence) {
  CHECK_EQUAL(RxStatus::kOk, checker.check(sync_frame(3)));
  CanFrame corrupted = sync_frame(4);
  corrupted.data[2] ^= 0xFF;
  CHECK_EQUAL(RxStatus::kBadCrc, checker.check(corrupted));
  CHECK_EQUAL(RxStatus::kOk, checker.check(sync_frame(4)));
}

TEST(RxChecker, RejectsOutOfRangeRawValuesAndCountsThem) {
  // yaw raw 31417 = 3.1417 rad, one step above the maximum 3.1416 (bits 48..63).
  const std::uint64_t yaw = std::uint64_t{31417} << 48;
  CHECK_EQUAL(RxStatus::kOutOfRange, checker.check(sealed(ids::kNavAttitude, 8, yaw, 0)));
  // yaw raw -31417 (0x8547 in 16 bits), one step below the minimum.
  const std::uint64_t yaw_low = std::uint64_t{0x8547} << 48;
  CHECK_EQUAL(RxStatus::kOutOfRange, checker.check(sealed(ids::kNavAttitude, 8, yaw_low, 1)));
  // CMD_MODE mode 0 and 4 are no modes (valid 1..3, bits 16..23).
  CHECK_EQUAL(RxStatus::kOutOfRange, checker.check(sealed(ids::kCmdMode, 3, 0, 0)));
  CHECK_EQUAL(RxStatus::kOutOfRange,
              checker.check(sealed(ids::kCmdMode, 3, std::uint64_t{4} << 16, 1)));
  // NODE_STATUS mode 5 (valid 0..4, bits 12..15).
  CHECK_EQUAL(RxStatus::kOutOfRange,
              checker.check(sealed(ids::kNodeStatus, 8, std::uint64_t{5} << 12, 0)));
  // CMD_PARAM value NaN (0x7FC00000 at bits 24..55) and +inf (0x7F800000).
  CHECK_EQUAL(RxStatus::kOutOfRange,
              checker.check(sealed(ids::kCmdParam, 7, std::uint64_t{0x7FC00000} << 24, 0)));
  CHECK_EQUAL(RxStatus::kOutOfRange,
              checker.check(sealed(ids::kCmdParam, 7, std::uint64_t{0x7F800000} << 24, 1)));
  LONGS_EQUAL(7, checker.counters().out_of_range);
  LONGS_EQUAL(0, checker.counters().accepted);
}

TEST(RxChecker, TheLimitsThemselvesAreInRange) {
  const std::uint64_t yaw = std::uint64_t{31416} << 48;
  CHECK_EQUAL(RxStatus::kOk, checker.check(sealed(ids::kNavAttitude, 8, yaw, 0)));
  CHECK_EQUAL(RxStatus::kOk, checker.check(sealed(ids::kCmdMode, 3, std::uint64_t{3} << 16, 0)));
}

TEST(RxChecker, AnOutOfRangeFrameStillAdvancesTheSequence) {
  CHECK_EQUAL(RxStatus::kOutOfRange, checker.check(sealed(ids::kCmdMode, 3, 0, 6)));
  CHECK_EQUAL(RxStatus::kOk, checker.check(sealed(ids::kCmdMode, 3, std::uint64_t{2} << 16, 7)));
}

TEST(RxChecker, RejectsUnknownIdsAndCountsThem) {
  CHECK_EQUAL(RxStatus::kUnknownId, checker.check(CanFrame{0x123, 8, {}}));
  CHECK_EQUAL(RxStatus::kUnknownId, checker.check(CanFrame{0x7FF, 0, {}}));
  // Beyond 11 bits, even when the low 11 bits are a known id.
  CHECK_EQUAL(RxStatus::kUnknownId, checker.check(CanFrame{0x880, 6, {}}));
  CHECK_EQUAL(RxStatus::kUnknownId, checker.check(CanFrame{0x1FFFFFFF, 8, {}}));
  LONGS_EQUAL(4, checker.counters().unknown_id);
}

TEST(RxChecker, SequencesArePerId) {
  CHECK_EQUAL(RxStatus::kOk, checker.check(sync_frame(0)));
  CHECK_EQUAL(RxStatus::kOk, checker.check(encode(NavDepth{}, 0).frame));
  CHECK_EQUAL(RxStatus::kOk, checker.check(sync_frame(1)));
  CHECK_EQUAL(RxStatus::kOk, checker.check(encode(NavDepth{}, 1).frame));
  LONGS_EQUAL(4, checker.counters().accepted);
}

TEST(RxChecker, ResynchroniseForgetsTheLastCounters) {
  CHECK_EQUAL(RxStatus::kOk, checker.check(sync_frame(5)));
  checker.resynchronise();
  CHECK_EQUAL(RxStatus::kOk, checker.check(sync_frame(5)));
  LONGS_EQUAL(2, checker.counters().accepted);
}

TEST(RxChecker, CountersBecomeTheRxErrorsMessage) {
  CHECK_EQUAL(RxStatus::kUnknownId, checker.check(CanFrame{0x123, 8, {}}));
  CanFrame bad = sync_frame(0);
  bad.dlc = 5;
  CHECK_EQUAL(RxStatus::kWrongDlc, checker.check(bad));
  CHECK_EQUAL(RxStatus::kWrongDlc, checker.check(bad));
  const Decoded<NodeRxErrors> decoded =
      decode<NodeRxErrors>(encode(rx_errors_message(checker.counters()), 0).frame);
  CHECK_EQUAL(RxStatus::kOk, decoded.status);
  LONGS_EQUAL(2, decoded.message.wrong_dlc);
  LONGS_EQUAL(1, decoded.message.unknown_id);
  LONGS_EQUAL(0, decoded.message.bad_crc);
}
