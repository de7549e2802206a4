// Cycle-time statistics in NODE_STATUS, overruns, and the two tick sources: SYNC drives the
// lockstep tick; the real-time source keeps absolute deadlines and skips missed ones.
#include <cstdint>

#include "firmware/node/tick_source.hpp"
#include "tests/node/node_bench.hpp"

// CppUTest last: its leak-detection macros redefine new.
#include <CppUTest/TestHarness.h>

using namespace auv;
using namespace auv::node;
using namespace auv::node::test;
using p::NodeMode;

TEST_GROUP(CycleStats) {
  NodeBench b;
  void setup() override {
    b.boot();
  }
};

TEST(CycleStats, StatusCarriesTheCycleTimeAndTheLongestSoFar) {
  const TickOutput a = b.tick(1234);
  LONGS_EQUAL(1234, a.status.cycle_time_us);
  LONGS_EQUAL(1234, a.status.max_cycle_time_us);
  const TickOutput c = b.tick(500);
  LONGS_EQUAL(500, c.status.cycle_time_us);
  LONGS_EQUAL(1234, c.status.max_cycle_time_us);
  LONGS_EQUAL(2, b.node.cycle_stats().ticks);
}

TEST(CycleStats, OverrunsAreCountedAndFlaggedOnce) {
  b.node.add_overruns(2);
  const TickOutput a = b.tick();
  LONGS_EQUAL(2, a.status.overruns);
  CHECK((a.status.fault_bits & p::fault::kOverrun) != 0);
  const TickOutput c = b.tick();
  LONGS_EQUAL(2, c.status.overruns);
  LONGS_EQUAL(0, c.status.fault_bits & p::fault::kOverrun);
}

TEST(CycleStats, LongCyclesSaturateOnTheWire) {
  const TickOutput a = b.tick(100'000);
  LONGS_EQUAL(65535, a.status.cycle_time_us);
  LONGS_EQUAL(100'000, b.node.cycle_stats().last_us);
}

TEST_GROUP(SyncTickSource) {
  NodeBench b;
  SyncTickSource source{b.node, b.bus.b(), b.clock};
  void setup() override {
    b.boot();
    (void)b.command(p::CmdMode{p::ModeRequest::Run});
  }
};

TEST(SyncTickSource, NothingHappensWithoutSync) {
  b.send_nav(start_pose_nav());
  b.seal();
  CHECK_FALSE(source.service(b.clock.now_us()).ticked);
  CHECK_TRUE(b.collect().ids.empty());
  LONGS_EQUAL(0, b.node.cycle_stats().ticks);
}

TEST(SyncTickSource, SyncRunsOneTickOnTheFramesBeforeIt) {
  for (std::uint32_t k = 1; k <= 3; ++k) {
    b.send_nav(start_pose_nav());
    b.send(p::Sync{k});
    b.seal();  // NAV_SEAL: the node acts on the group, SYNC last
    CHECK_TRUE(source.service(b.clock.now_us()).ticked);
    const TickOutput out = b.collect();
    CHECK_TRUE(out.has_status);
    CHECK_TRUE(out.status.mode == NodeMode::Run);
    DOUBLES_EQUAL(200.0 * k, out.act.port_rpm, 0.5);  // stepped each time
  }
  LONGS_EQUAL(3, b.node.cycle_stats().ticks);
}

TEST(SyncTickSource, AnUnsealedSyncRunsNoTick) {
  b.send_nav(start_pose_nav());
  b.send(p::Sync{1});
  CHECK_FALSE(source.service(b.clock.now_us()).ticked);  // held: the seal has not come
  CHECK_TRUE(b.collect().ids.empty());
  b.seal();
  CHECK_TRUE(source.service(b.clock.now_us()).ticked);
  CHECK_TRUE(b.collect().status.mode == NodeMode::Run);
}

TEST(SyncTickSource, SyncTicksAreTheWatchdogsTime) {
  b.send_nav(start_pose_nav());
  b.send(p::Sync{100});
  b.seal();
  (void)source.service(b.clock.now_us());
  // Three SYNC later without navigation (ticks 101..103): failsafe at 103, 0.3 s.
  for (std::uint32_t k = 101; k <= 103; ++k) {
    b.send(p::Sync{k});
    b.seal();
    (void)source.service(b.clock.now_us());
    const NodeMode expected = k < 103 ? NodeMode::Run : NodeMode::Failsafe;
    CHECK_TRUE(b.collect().status.mode == expected);
  }
}

TEST_GROUP(RealtimeTickSource) {
  NodeBench b;
  RealtimeTickSource source{b.node, b.bus.b(), b.clock};
  void setup() override {
    b.boot();
  }
};

TEST(RealtimeTickSource, TicksOnAbsoluteDeadlinesOnePeriodApart) {
  const hal::Micros t0 = b.clock.now_us();
  source.start();
  for (int i = 1; i <= 5; ++i) {
    b.send_nav(start_pose_nav());
    b.seal();
    const RealtimeTick t = source.run_one();
    LONGS_EQUAL(t0 + i * Node::kPeriod_us, b.clock.now_us());  // slept to the deadline
    LONGS_EQUAL(0, t.lateness_us);
    LONGS_EQUAL(0, t.missed);
    CHECK_TRUE(b.collect().has_status);
  }
  LONGS_EQUAL(t0 + 6 * Node::kPeriod_us, source.next_deadline_us());
}

TEST(RealtimeTickSource, ALateStartIsMeasuredAndMissedDeadlinesAreSkipped) {
  const hal::Micros t0 = b.clock.now_us();
  source.start();            // deadline t0 + 100 ms
  b.clock.advance(350'000);  // the process was stalled for 350 ms
  const RealtimeTick t = source.run_one();
  LONGS_EQUAL(250'000, t.lateness_us);
  LONGS_EQUAL(2, t.missed);  // t0 + 200 and + 300 ms passed; next is + 400 ms
  LONGS_EQUAL(t0 + 400'000, source.next_deadline_us());
  LONGS_EQUAL(2, b.node.cycle_stats().overruns);
}

TEST(RealtimeTickSource, NavigationBetweenDeadlinesFeedsTheTickAndSyncIsIgnored) {
  (void)b.command(p::CmdMode{p::ModeRequest::Run});
  source.start();
  b.send_nav(start_pose_nav());
  b.send(p::Sync{7});
  b.seal();
  (void)source.run_one();
  const TickOutput out = b.collect();
  CHECK_TRUE(out.status.mode == NodeMode::Run);
  DOUBLES_EQUAL(200.0, out.act.port_rpm, 0.5);
  LONGS_EQUAL(1, b.node.cycle_stats().ticks);
}
