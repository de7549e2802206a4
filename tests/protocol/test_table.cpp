// The table's lookups, the sender's counter sequence and the bus time of the message set.
#include <CppUTest/TestHarness.h>

#include <cstdint>

#include "firmware/protocol/bus_load.hpp"
#include "firmware/protocol/codec.hpp"
#include "firmware/protocol/rx_checker.hpp"
#include "firmware/protocol/table.hpp"
#include "firmware/protocol/tx_sequencer.hpp"
#include "tests/protocol/test_support.hpp"

using namespace auv::protocol;

TEST_GROUP(Table){};

TEST(Table, FindsEveryIdAndNothingElse) {
  for (std::size_t i = 0; i < kMessageCount; ++i) {
    LONGS_EQUAL(i, message_index(kMessages[i].id));
    POINTERS_EQUAL(&kMessages[i], find_message(kMessages[i].id));
  }
  POINTERS_EQUAL(nullptr, find_message(0x000));
  POINTERS_EQUAL(nullptr, find_message(0x7FF));
  LONGS_EQUAL(kMessageCount, message_index(0x123));
}

TEST(Table, TypedMessagesPointAtTheirEntries) {
  STRCMP_EQUAL("NAV_POSITION", std::string(spec_of<NavPosition>().name).c_str());
  STRCMP_EQUAL("ACT_COMMAND", std::string(spec_of<ActCommand>().name).c_str());
  LONGS_EQUAL(0x080, spec_of<Sync>().id);
}

TEST(Table, SyncOutranksNavigationWhichOutranksTelemetry) {
  // Lower id wins arbitration: commands, then SYNC, actuators, navigation, status, telemetry.
  CHECK(ids::kCmdMode < ids::kSync);
  CHECK(ids::kSync < ids::kActCommand);
  CHECK(ids::kActCommand < ids::kNavPosition);
  CHECK(ids::kNavGroundVelocity < ids::kNodeStatus);
  CHECK(ids::kNodeStatus < ids::kTlmTracking);
}

TEST_GROUP(TxSequencer) {
  TxSequencer sequencer;
};

TEST(TxSequencer, CountsPerIdFromZeroAndWraps) {
  for (unsigned i = 0; i < 17; ++i) {
    const Encoded encoded = sequencer.encode(Sync{});
    LONGS_EQUAL(i % 16, e2e::counter_of(encoded.frame));
  }
  LONGS_EQUAL(0, e2e::counter_of(sequencer.encode(NavDepth{}).frame));
  LONGS_EQUAL(1, sequencer.next_counter(ids::kNavDepth));
  LONGS_EQUAL(1, sequencer.next_counter(ids::kSync));
}

TEST(TxSequencer, ItsFramesPassTheChecker) {
  RxChecker checker;
  for (unsigned i = 0; i < 50; ++i) {
    CHECK_EQUAL(RxStatus::kOk, checker.check(sequencer.encode(NavPosition{}).frame));
  }
  LONGS_EQUAL(50, checker.counters().accepted);
}

TEST_GROUP(BusLoad){};

TEST(BusLoad, FrameLengthsOfClassicBaseFrames) {
  // 47 overhead bits + 8 per byte; stuffing at most floor((34 + 8n - 1) / 4).
  LONGS_EQUAL(111, bus_load::nominal_frame_bits(8));
  LONGS_EQUAL(135, bus_load::worst_case_frame_bits(8));  // 111 + 24
  LONGS_EQUAL(115, bus_load::worst_case_frame_bits(6));  // 95 + 20
  LONGS_EQUAL(105, bus_load::worst_case_frame_bits(5));  // 87 + 18
  LONGS_EQUAL(55, bus_load::worst_case_frame_bits(0));   // 47 + 8
}

TEST(BusLoad, MessageSetUsesAboutFourPercentOf500kbit) {
  // Per 100 ms tick: SYNC (6 B) 115, NAV_DEPTH (5 B) 105, thirteen 8-byte frames (ACT, five
  // NAV, NODE_STATUS, six TLM) 13 * 135 = 1755: 1975 bits -> 19750 bit/s; NODE_RX_ERRORS
  // 135 bit/s once a second.
  LONGS_EQUAL(19885, bus_load::periodic_worst_case_bits_per_s());
  // Nominal: 95 + 87 + 13 * 111 = 1625 per tick -> 16250, + 111.
  LONGS_EQUAL(16361, bus_load::periodic_nominal_bits_per_s());
}
