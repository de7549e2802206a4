// Supervision in the node: a monitor that trips in RUN moves the node to ABORT with its
// reason and the ascent starts on that tick; a failsafe longer than its limit becomes an
// abort with the open-loop ascent; near the surface the propellers stop.
#include <CppUTest/TestHarness.h>

#include "tests/node/node_bench.hpp"
#include "tests/support/real_value.hpp"

using namespace auv::node;
using namespace auv::node::test;
using p::AckResult;
using p::NodeMode;

namespace {

NodeConfig config_with(const MonitorLimits& limits) {
  NodeConfig c;
  c.path_id = path_id::kPaperSpiral;
  c.parameters.monitors = limits;
  return c;
}

}  // namespace

TEST_GROUP(Supervision) {
  NodeBench b;
};

TEST(Supervision, ADepthBeyondTheLimitAbortsOnTheTickItIsSeen) {
  MonitorLimits l;
  l.max_depth_m = 5.0f;
  b.boot(config_with(l));
  CHECK_TRUE(b.command(p::CmdMode{p::ModeRequest::Run}).result == AckResult::Accepted);
  for (int i = 0; i < 5; ++i) {
    CHECK_TRUE(b.tick_with_nav().status.mode == NodeMode::Run);  // 0.5 m deep
  }
  auv::core::NavSample deep = start_pose_nav();
  deep.depth_m = auv::test::real(5.5f);
  b.send_nav(deep);
  const TickOutput out = b.tick();
  CHECK_TRUE(out.status.mode == NodeMode::Abort);
  CHECK_TRUE(b.node.abort_reason() == AbortReason::Depth);
  DOUBLES_EQUAL(auv::test::value(auv::core::AscentConfig{}.rpm), out.act.port_rpm, 0.5);
  CHECK(out.act.stern_plane_rad < 0.0);
  // RUN is refused until the operator has seen it and commanded IDLE.
  CHECK_TRUE(b.command(p::CmdMode{p::ModeRequest::Run}).result == AckResult::RejectedInMode);
}

TEST(Supervision, TheLimitsAreSetOverTheBusAsParameters) {
  // Booted with the defaults (as auv-fw is), then told over the bus: the depth limit of the
  // test above, as parameter 14, trips the same way; the ack reads the value back.
  b.boot(config_with(MonitorLimits{}));
  const p::CmdAck set = b.command(p::CmdParam{auv::node::param::kMaxDepth, 5.0f});
  CHECK_TRUE(set.result == AckResult::Accepted);
  DOUBLES_EQUAL(5.0, set.value, 0.0);
  DOUBLES_EQUAL(5.0, b.node.parameters().monitors.max_depth_m, 0.0);
  CHECK_TRUE(b.command(p::CmdParam{auv::node::param::kMaxDepth, -5.0f}).result ==
             AckResult::ValueOutOfRange);
  CHECK_TRUE(b.command(p::CmdMode{p::ModeRequest::Run}).result == AckResult::Accepted);
  (void)b.tick_with_nav();
  // Not in RUN.
  CHECK_TRUE(b.command(p::CmdParam{auv::node::param::kMaxDepth, 50.0f}).result ==
             AckResult::RejectedInMode);
  auv::core::NavSample deep = start_pose_nav();
  deep.depth_m = auv::test::real(5.5f);
  b.send_nav(deep);
  CHECK_TRUE(b.tick().status.mode == NodeMode::Abort);
  CHECK_TRUE(b.node.abort_reason() == AbortReason::Depth);
}

TEST(Supervision, AtTheSurfaceThePropellersStop) {
  b.boot();
  CHECK_TRUE(b.command(p::CmdMode{p::ModeRequest::Run}).result == AckResult::Accepted);
  (void)b.tick_with_nav();
  CHECK_TRUE(b.command(p::CmdMode{p::ModeRequest::Abort}).result == AckResult::Accepted);
  auv::core::NavSample n = start_pose_nav();
  n.depth_m = auv::test::real(3.0f);
  b.send_nav(n);
  CHECK(b.tick().act.port_rpm > 100.0);
  n.depth_m = auv::test::real(0.4f);
  b.send_nav(n);
  const TickOutput top = b.tick();
  CHECK_TRUE(b.node.at_surface());
  DOUBLES_EQUAL(0.0, top.act.port_rpm, 0.0);
  DOUBLES_EQUAL(0.0, top.act.starboard_rpm, 0.0);
  CHECK_TRUE(top.status.mode == NodeMode::Abort);
}

TEST(Supervision, AFailsafeLongerThanItsLimitBecomesTheOpenLoopAscent) {
  MonitorLimits l;
  l.navigation_lost_time_s = 2.0f;
  b.boot(config_with(l));
  CHECK_TRUE(b.command(p::CmdMode{p::ModeRequest::Run}).result == AckResult::Accepted);
  for (int i = 0; i < 20; ++i) {
    (void)b.tick_with_nav();
  }
  // The cut: failsafe from the third tick (0.3 s); the abort more than 2 s after that.
  int failsafe_at = -1;
  int abort_at = -1;
  TickOutput out;
  for (int k = 1; k <= 40 && abort_at < 0; ++k) {
    out = b.tick();
    if (failsafe_at < 0 && out.status.mode == NodeMode::Failsafe) {
      failsafe_at = k;
    }
    if (out.status.mode == NodeMode::Abort) {
      abort_at = k;
    }
  }
  LONGS_EQUAL(3, failsafe_at);
  LONGS_EQUAL(3 + 21, abort_at);  // 2.1 s of failsafe: more than 2 s
  CHECK_TRUE(b.node.abort_reason() == AbortReason::NavigationLost);
  const auv::core::AscentConfig ascent{};
  DOUBLES_EQUAL(auv::test::value(ascent.open_loop_rpm), out.act.port_rpm, 0.5);
  DOUBLES_EQUAL(-auv::test::value(ascent.open_loop_stern_rad), out.act.stern_plane_rad, 2e-4);
}

TEST(Supervision, UnusableLimitsKeepTheNodeInBoot) {
  MonitorLimits l;
  l.max_depth_m = -1.0f;
  CHECK_TRUE(b.node.boot(config_with(l)) == BootResult::kBadSupervision);
  CHECK_TRUE(b.node.mode() == NodeMode::Boot);
}
