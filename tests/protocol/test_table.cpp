// The table's lookups, the sender's counter sequence and the bus time of the message set.
#include <CppUTest/TestHarness.h>

#include <cstdint>

#include "firmware/protocol/bus_load.hpp"
#include "firmware/protocol/codec.hpp"
#include "firmware/protocol/rx_checker.hpp"
#include "firmware/protocol/table.hpp"
#include "firmware/protocol/tx_sequencer.hpp"
#include "hal/loopback/ram_freshness_store.hpp"
#include "tests/protocol/test_support.hpp"
#include "tests/support/bus_key.hpp"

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
  auv::hal::RamFreshnessStore store;
  TxSequencer sequencer{auv::test::test_bus_key(), store, Node::Sim};
};

TEST(TxSequencer, CountsGroupsPerStreamFromOneAndWraps) {
  for (unsigned i = 1; i <= 17; ++i) {
    const Encoded sync = sequencer.encode(Sync{});
    const Encoded depth = sequencer.encode(NavDepth{});
    LONGS_EQUAL(i % 16, e2e::counter_of(sync.frame));  // every frame of the group ...
    LONGS_EQUAL(i % 16, e2e::counter_of(depth.frame));
    LONGS_EQUAL(i % 16, e2e::counter_of(sequencer.seal(ids::kNavSeal).seal()));  // ... its seal
  }
  LONGS_EQUAL(2, sequencer.next_counter(ids::kNavDepth));
  LONGS_EQUAL(2, sequencer.next_counter(ids::kNavSeal));
  LONGS_EQUAL(1, sequencer.next_counter(ids::kCmdMode));  // another stream's groups
  LONGS_EQUAL(1, e2e::counter_of(sequencer.encode(CmdParam{}).frame));
}

TEST(TxSequencer, ItsFramesPassTheCheckerOnceSealed) {
  auv::hal::RamFreshnessStore node_store;
  RxChecker checker{auv::test::test_bus_key(), node_store, Node::Autopilot};
  for (unsigned i = 0; i < 50; ++i) {
    CHECK_EQUAL(RxStatus::kPending, checker.check(sequencer.encode(NavPosition{}).frame));
    RxStatus status = RxStatus::kUnknownId;
    for (const CanFrame& f : sequencer.seal(ids::kNavSeal)) {
      status = checker.check(f);
    }
    CHECK_EQUAL(RxStatus::kOk, status);
    LONGS_EQUAL(i == 0 ? 2 : 1, checker.committed().size());  // the first with its sync
  }
  LONGS_EQUAL(101, checker.counters().accepted);
  LONGS_EQUAL(0, checker.counters().rejected());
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

TEST(BusLoad, MessageSetUsesUnderFivePercentOf500kbit) {
  // Per 100 ms tick: SYNC and NAV_ORIGIN (6 B) 2 * 115, NAV_DEPTH (5 B) 105, fifteen 8-byte
  // frames (ACT, five NAV, NAV_SEAL, NODE_STATUS, six TLM, NODE_SEAL) 15 * 135 = 2025: 2360
  // bits -> 23600 bit/s; NODE_RX_ERRORS, NODE_RX_CONTENT, NODE_RX_SEQUENCE, NODE_HEALTH and
  // NODE_AUTH 5 * 135 bit/s once a second.
  LONGS_EQUAL(24275, bus_load::periodic_worst_case_bits_per_s());
  // Nominal: 2 * 95 + 87 + 15 * 111 = 1942 per tick -> 19420, + 5 * 111.
  LONGS_EQUAL(19975, bus_load::periodic_nominal_bits_per_s());
}
