// Bad frames: each kind counted, reported in NODE_RX_ERRORS and the status fault bit, and
// none of them changes what the node does.
#include <cstdint>

#include "firmware/protocol/e2e.hpp"
#include "tests/node/node_bench.hpp"

// CppUTest last: its leak-detection macros redefine new.
#include <CppUTest/TestHarness.h>

using namespace auv;
using namespace auv::node;
using namespace auv::node::test;
using p::NodeMode;

TEST_GROUP(RxErrors) {
  NodeBench b;
  void setup() override {
    b.boot();
    (void)b.command(p::CmdMode{p::ModeRequest::Run});
    (void)b.tick_with_nav();
  }
};

TEST(RxErrors, EachKindOfBadFrameIsCountedAndReported) {
  // Frames that fail DLC or CRC never reach the counter check, so they need not be in
  // sequence; the bench's own counters stay untouched for the next tick's frames.
  const p::CanFrame f = p::encode(p::NavPosition{1.0f, 2.0f, true}, 9).frame;
  p::CanFrame wrong_dlc = f;
  wrong_dlc.dlc = 7;
  p::CanFrame bad_crc = f;
  bad_crc.data[3] ^= 0x40;
  p::CanFrame unknown{0x043, 3, {}};  // inside the node's filter, not in the table
  unknown.data[1] = 0;
  unknown.data[0] = p::e2e::compute_crc(unknown);
  p::CanFrame out_of_range = b.tx.encode(p::NavAttitude{0.0f, 0.0f, 0.0f, true}).frame;
  out_of_range.data[6] = 0xFF;  // yaw raw 0x7FFF..: beyond +-31416
  out_of_range.data[7] = 0x7F;
  out_of_range.data[0] = p::e2e::compute_crc(out_of_range);
  const p::CanFrame repeat = b.tx.encode(p::NavDepth{1.0f, true}).frame;
  for (const p::CanFrame& bad : {wrong_dlc, bad_crc, unknown, out_of_range, repeat, repeat}) {
    b.send_frame(bad);
  }
  const TickOutput out = b.tick();
  const p::RxCounters& c = b.node.rx_counters();
  LONGS_EQUAL(1, c.wrong_dlc);
  LONGS_EQUAL(1, c.bad_crc);
  LONGS_EQUAL(1, c.unknown_id);
  LONGS_EQUAL(1, c.out_of_range);
  LONGS_EQUAL(1, c.repeated_counter);
  CHECK((out.status.fault_bits & p::fault::kRxErrors) != 0);
  CHECK_TRUE(out.status.mode == NodeMode::Run);  // an incomplete reading: holding, no more
  // The next status has no new rejection: the bit clears.
  LONGS_EQUAL(0, b.tick_with_nav().status.fault_bits & p::fault::kRxErrors);
  // Once a second the counts go out (tick 10 here).
  TickOutput report;
  while (!(report = b.tick_with_nav()).has_rx_errors) {
  }
  LONGS_EQUAL(1, report.rx_errors.wrong_dlc);
  LONGS_EQUAL(1, report.rx_errors.bad_crc);
  LONGS_EQUAL(1, report.rx_errors.repeated_counter);
  LONGS_EQUAL(1, report.rx_errors.out_of_range);
  LONGS_EQUAL(1, report.rx_errors.unknown_id);
}

TEST(RxErrors, ASkippedCounterLosesOneFrameAndTheStreamRecovers) {
  (void)b.tx.encode(p::NavPosition{});           // the frame that never arrives
  const TickOutput skipped = b.tick_with_nav();  // the position frame is rejected
  LONGS_EQUAL(1, b.node.rx_counters().skipped_counter);
  CHECK_TRUE(skipped.status.mode == NodeMode::Run);
  // Next tick every part arrives again and the node steps (not holding: the rpm ramps on).
  const TickOutput next = b.tick_with_nav();
  CHECK(next.act.port_rpm > skipped.act.port_rpm);
}

TEST(RxErrors, GarbageNeverCrashesOrStopsTheNode) {
  std::uint32_t seed = 12345;
  for (int i = 0; i < 2000; ++i) {
    p::CanFrame f;
    seed = seed * 1103515245u + 12345u;
    f.id = 0x040 + (seed >> 8) % 0xE0;
    f.dlc = static_cast<std::uint8_t>((seed >> 16) % 9);
    for (auto& byte : f.data) {
      seed = seed * 1103515245u + 12345u;
      byte = static_cast<std::uint8_t>(seed >> 24);
    }
    b.send_frame(f);
    if (i % 50 == 0) {
      (void)b.tick();
    }
  }
  b.deliver();
  CHECK(b.node.rx_counters().rejected() > 0);
  // Still answering, and the mode is one of the five.
  const TickOutput out = b.tick_with_nav();
  CHECK_TRUE(out.has_status);
  CHECK(static_cast<int>(out.status.mode) <= static_cast<int>(NodeMode::Failsafe));
}
