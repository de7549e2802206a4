// The navigation watchdog and the failsafe: a cut goes to failsafe within 0.3 s (three
// ticks of the last fresh reading), the failsafe command, no way out without fresh data and
// a RUN command, and the resume with the path progress kept.
#include <cstdint>

#include "firmware/node/nav_watchdog.hpp"
#include "tests/node/node_bench.hpp"
#include "tests/support/real_value.hpp"

// CppUTest last: its leak-detection macros redefine new.
#include <CppUTest/TestHarness.h>

using namespace auv;
using namespace auv::node;
using namespace auv::node::test;
using p::AckResult;
using p::NodeMode;

TEST_GROUP(Failsafe) {
  NodeBench b;
  void setup() override {
    b.boot();
    CHECK_TRUE(b.command(p::CmdMode{p::ModeRequest::Run}).result == AckResult::Accepted);
    for (int i = 0; i < 50; ++i) {
      (void)b.tick_with_nav();
    }
  }
  void check_failsafe_command(const TickOutput& out) {
    DOUBLES_EQUAL(0.0, out.act.port_rpm, 0.0);
    DOUBLES_EQUAL(0.0, out.act.starboard_rpm, 0.0);
    DOUBLES_EQUAL(0.0, out.act.rudder_rad, 0.0);
    // Stern plane to rise: negative (nose up), by the failsafe parameter (0.2 mrad wire step).
    DOUBLES_EQUAL(-0.2618, out.act.stern_plane_rad, 1e-4);
  }
};

TEST(Failsafe, ANavigationCutEngagesTheFailsafeOnTheThirdTick) {
  const TickOutput last_fresh = b.tick_with_nav();
  const TickOutput first = b.tick();   // 0.1 s old: hold
  const TickOutput second = b.tick();  // 0.2 s: hold
  CHECK_TRUE(first.status.mode == NodeMode::Run);
  CHECK_TRUE(second.status.mode == NodeMode::Run);
  DOUBLES_EQUAL(last_fresh.act.port_rpm, first.act.port_rpm, 0.0);
  DOUBLES_EQUAL(last_fresh.act.rudder_rad, second.act.rudder_rad, 0.0);
  const TickOutput third = b.tick();  // 0.3 s: failsafe
  CHECK_TRUE(third.status.mode == NodeMode::Failsafe);
  CHECK((third.status.fault_bits & p::fault::kNavStale) != 0);
  CHECK((third.status.fault_bits & p::fault::kFailsafe) != 0);
  check_failsafe_command(third);
  // The rest of a 1 s cut: failsafe throughout.
  for (int i = 0; i < 7; ++i) {
    const TickOutput out = b.tick();
    CHECK_TRUE(out.status.mode == NodeMode::Failsafe);
    check_failsafe_command(out);
  }
}

TEST(Failsafe, FreshDataAloneDoesNotLeaveTheFailsafe) {
  for (int i = 0; i < 10; ++i) {
    (void)b.tick();
  }
  for (int i = 0; i < 5; ++i) {
    const TickOutput out = b.tick_with_nav();
    CHECK_TRUE(out.status.mode == NodeMode::Failsafe);
    LONGS_EQUAL(0, out.status.fault_bits & p::fault::kNavStale);  // fresh, and says so
    check_failsafe_command(out);
  }
}

TEST(Failsafe, RunWithoutFreshDataIsRefused) {
  for (int i = 0; i < 10; ++i) {
    (void)b.tick();
  }
  CHECK_TRUE(b.command(p::CmdMode{p::ModeRequest::Run}).result == AckResult::RejectedInMode);
  CHECK_TRUE(b.tick().status.mode == NodeMode::Failsafe);
}

TEST(Failsafe, RunAfterFreshDataResumesThePathWhereItWas) {
  const float progress_before = b.tick_with_nav().guidance.progress_m;
  for (int i = 0; i < 10; ++i) {
    (void)b.tick();
  }
  (void)b.tick_with_nav();  // data back: still failsafe
  CHECK_TRUE(b.command(p::CmdMode{p::ModeRequest::Run}).result == AckResult::Accepted);
  const TickOutput resumed = b.tick_with_nav();
  CHECK_TRUE(resumed.status.mode == NodeMode::Run);
  CHECK(resumed.guidance.progress_m >= progress_before - 0.01f);  // not back at the start
  // Out of the failsafe command at the slew limits: 200 rpm and 0.052 rad per tick.
  DOUBLES_EQUAL(200.0, resumed.act.port_rpm, 0.5);
  CHECK(resumed.act.stern_plane_rad >= -0.2618f + 0.05f);
}

TEST(Failsafe, InvalidNavigationEngagesTheFailsafeAtOnce) {
  core::NavSample n = start_pose_nav();
  b.send_nav(n);
  b.send(p::NavDepth{auv::test::wire(n.depth_m),
                     false});  // the depth sensor says its value is unusable
  // Its own counter follows the one above, so the frame is accepted; the depth part is now
  // invalid and the reading complete.
  const TickOutput out = b.tick();
  CHECK_TRUE(out.status.mode == NodeMode::Failsafe);
  CHECK((out.status.fault_bits & p::fault::kNavInvalid) != 0);
  check_failsafe_command(out);
}

TEST(Failsafe, APositionBeyondTheWiresRangeIsLostNavigationNotTheRangesEdge) {
  // Within range the sample goes out valid; a metre beyond it (north or east), NAV_POSITION
  // says its value is unusable rather than carrying the saturated edge, and the node fails
  // safe at once instead of flying a position that is not the vehicle's.
  core::NavSample n = start_pose_nav();
  n.north_m = auv::test::real(p::kNavPositionLimit_m - 1.0f);
  CHECK_TRUE(nav_messages(n, 0, 0).position.valid);
  n.north_m = auv::test::real(p::kNavPositionLimit_m + 1.0f);
  CHECK_FALSE(nav_messages(n, 0, 0).position.valid);
  CHECK_TRUE(nav_messages(n, 0, 0).depth.valid);
  n.north_m = auv::test::real(0.0f);
  n.east_m = auv::test::real(-p::kNavPositionLimit_m - 1.0f);
  CHECK_FALSE(nav_messages(n, 0, 0).position.valid);
  b.send_nav(n);
  const TickOutput out = b.tick();
  CHECK_TRUE(out.status.mode == NodeMode::Failsafe);
  CHECK((out.status.fault_bits & p::fault::kNavInvalid) != 0);
  check_failsafe_command(out);
}

TEST(Failsafe, AbortFromFailsafeNeedsIdleToLeave) {
  for (int i = 0; i < 4; ++i) {
    (void)b.tick();
  }
  CHECK_TRUE(b.command(p::CmdMode{p::ModeRequest::Abort}).result == AckResult::Accepted);
  (void)b.tick_with_nav();
  CHECK_TRUE(b.command(p::CmdMode{p::ModeRequest::Run}).result == AckResult::RejectedInMode);
  CHECK_TRUE(b.command(p::CmdMode{p::ModeRequest::Idle}).result == AckResult::Accepted);
}

TEST_GROUP(NavWatchdog) {
  NavWatchdog w{300'000};
};

TEST(NavWatchdog, StaleAtTheTimeoutNotBefore) {
  CHECK_TRUE(w.update(0, false, false).stale);  // never had a reading
  CHECK_TRUE(w.update(1'000'000, true, true).health == NavHealth::kFresh);
  CHECK_TRUE(w.update(1'299'999, false, false).health == NavHealth::kHolding);
  CHECK_TRUE(w.update(1'300'000, false, false).health == NavHealth::kLost);
  CHECK_TRUE(w.status().stale);
}

TEST(NavWatchdog, AnInvalidReadingIsLostUntilAValidOne) {
  CHECK_TRUE(w.update(0, true, true).health == NavHealth::kFresh);
  const NavStatus s = w.update(100'000, true, false);
  CHECK_TRUE(s.health == NavHealth::kLost);
  CHECK_TRUE(s.invalid);
  CHECK_FALSE(s.stale);
  CHECK_TRUE(w.update(200'000, false, false).health == NavHealth::kLost);
  CHECK_TRUE(w.update(300'000, true, true).health == NavHealth::kFresh);
}

TEST(NavWatchdog, TimeGoingBackwardsForgetsTheLastReading) {
  CHECK_TRUE(w.update(5'000'000, true, true).health == NavHealth::kFresh);
  CHECK_TRUE(w.update(100'000, false, false).stale);
}
