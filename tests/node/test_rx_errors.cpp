// Bad frames: each kind counted, reported in NODE_RX_ERRORS and the status fault bit, and
// none of them changes what the node does.
#include <cmath>
#include <cstdint>

#include "firmware/protocol/e2e.hpp"
#include "tests/node/node_bench.hpp"
#include "tests/support/real_value.hpp"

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
  // None of these is made with the bench's sequencer, so its streams stay untouched.
  const p::CanFrame f = p::encode(p::NavPosition{1.0f, 2.0f, true}, 9).frame;
  p::CanFrame wrong_dlc = f;
  wrong_dlc.dlc = 7;
  p::CanFrame bad_crc = f;
  bad_crc.data[3] ^= 0x40;
  // Not in the table. Every id the node's filters pass is in it (NAV_FRESHNESS took 0x118),
  // so this one is handed to the node directly, as a bus without filters would.
  p::CanFrame unknown{0x119, 3, {}};
  unknown.data[1] = 0;
  unknown.data[0] = p::e2e::compute_crc(unknown);
  p::CanFrame out_of_range = p::encode(p::NavAttitude{0.0f, 0.0f, 0.0f, true}, 4).frame;
  out_of_range.data[6] = 0xFF;  // yaw raw 0x7FFF..: beyond +-31416
  out_of_range.data[7] = 0x7F;
  out_of_range.data[0] = p::e2e::compute_crc(out_of_range);
  // The NAV_DEPTH frame the node accepted last tick, again, twice (a replay): the first is
  // held (the last group's counter may be a restarted sender's) and dropped, unsealed, when
  // the next group commits; the second is a copy of a held frame.
  const auto last = static_cast<std::uint8_t>(b.tx.next_counter(p::ids::kNavDepth) - 1u);
  const p::CanFrame repeat =
      p::encode(p::NavDepth{auv::test::wire(start_pose_nav().depth_m), true}, last).frame;
  // A stranger's seal: correct CRC, the next counter and freshness bits, a made-up tag.
  const std::uint32_t next = b.tx.next_value(p::Stream::Nav);
  p::CanFrame seal =
      p::encode(p::NavSeal{static_cast<std::uint16_t>((next >> 4) & 0xFu), 0x7F, 0x12345678u},
                b.tx.next_counter(p::ids::kNavSeal))
          .frame;
  for (const p::CanFrame& bad : {wrong_dlc, bad_crc, out_of_range, repeat, repeat, seal}) {
    b.send_frame(bad);
  }
  CHECK_TRUE(b.node.handle(unknown).kind == FrameKind::kRejected);
  const TickOutput out = b.tick();
  const p::RxCounters& c = b.node.rx_counters();
  LONGS_EQUAL(1, c.wrong_dlc);
  LONGS_EQUAL(1, c.bad_crc);
  LONGS_EQUAL(1, c.unknown_id);
  LONGS_EQUAL(1, c.out_of_range);
  LONGS_EQUAL(1, c.repeated_counter);
  LONGS_EQUAL(1, c.bad_seal);
  LONGS_EQUAL(0, c.unsealed);
  CHECK((out.status.fault_bits & p::fault::kRxErrors) != 0);
  CHECK_TRUE(out.status.mode == NodeMode::Run);  // no reading this tick: holding, no more
  // The next tick's group drops the held replay (unsealed: the bit again); then no new
  // rejection: the bit clears.
  CHECK((b.tick_with_nav().status.fault_bits & p::fault::kRxErrors) != 0);
  LONGS_EQUAL(0, b.tick_with_nav().status.fault_bits & p::fault::kRxErrors);
  // Once a second the counts go out (tick 10 here).
  TickOutput report;
  while (!(report = b.tick_with_nav()).has_rx_errors) {
  }
  LONGS_EQUAL(1, report.rx.errors.wrong_dlc);
  LONGS_EQUAL(1, report.rx.errors.bad_crc);
  LONGS_EQUAL(1, report.rx.errors.unknown_id);
  LONGS_EQUAL(1, report.rx.content.out_of_range);
  LONGS_EQUAL(1, report.rx.content.bad_seal);
  LONGS_EQUAL(1, report.rx.content.unsealed);
  LONGS_EQUAL(1, report.rx.sequence.repeated_counter);
  LONGS_EQUAL(0, report.rx.sequence.skipped_counter);
  LONGS_EQUAL(c.accepted & 0xFFFF, report.rx.sequence.accepted);
}

TEST(RxErrors, AStrangersWellFormedNavigationIsNeverFlown) {
  // A position 5 km away with a correct CRC and the very counter the genuine frame will
  // carry, sent before it: held, and dropped when the genuine group's seal comes.
  const TickOutput before = b.tick_with_nav();
  p::CanFrame stranger =
      p::encode(p::NavPosition{5000.0f, -5000.0f, true}, b.tx.next_counter(p::ids::kNavPosition))
          .frame;
  b.send_frame(stranger);
  const TickOutput out = b.tick_with_nav();
  LONGS_EQUAL(1, b.node.rx_counters().unsealed);
  CHECK_TRUE(out.status.mode == NodeMode::Run);
  CHECK(out.act.port_rpm > before.act.port_rpm);  // stepped on the genuine reading
  CHECK(std::fabs(out.tracking.cross_track_m - before.tracking.cross_track_m) < 1.0f);
  // A stranger's invalid reading (valid = 0) alone, with nothing genuine: never acted on,
  // so no failsafe for it.
  stranger = p::encode(p::NavDepth{1.0f, false}, b.tx.next_counter(p::ids::kNavDepth)).frame;
  b.send_frame(stranger);
  CHECK_TRUE(b.tick().status.mode == NodeMode::Run);
  CHECK_TRUE(b.tick_with_nav().status.mode == NodeMode::Run);
}

TEST(RxErrors, ALostGroupOrSealCostsOneTickAndTheStreamRecovers) {
  const TickOutput first = b.tick_with_nav();
  // A whole group and its seal never arrive.
  (void)b.tx.encode(p::NavPosition{});
  (void)b.tx.seal(p::ids::kNavSeal);
  const TickOutput after_lost_group = b.tick_with_nav();  // seal two ahead: accepted
  CHECK(after_lost_group.act.port_rpm > first.act.port_rpm);
  // The frames arrive, their seal does not: the node holds the last command.
  b.send_nav(start_pose_nav());
  (void)b.tx.seal(p::ids::kNavSeal);
  const TickOutput held = b.tick();
  CHECK_TRUE(held.status.mode == NodeMode::Run);
  DOUBLES_EQUAL(after_lost_group.act.port_rpm, held.act.port_rpm, 0.0);
  // Next tick every part arrives again and the node steps (the rpm ramps on).
  const TickOutput next = b.tick_with_nav();
  CHECK(next.act.port_rpm > held.act.port_rpm);
  LONGS_EQUAL(7, b.node.rx_counters().unsealed);  // the frames whose seal was lost
  LONGS_EQUAL(0, b.node.rx_counters().skipped_counter);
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
