// The mode machine and the commands: boot, idle, run, abort; acknowledgements; what each
// mode refuses; and what a tick sends in each mode.
#include <cstdint>

#include "tests/node/node_bench.hpp"
#include "tests/support/real_value.hpp"

// CppUTest last: its leak-detection macros redefine new.
#include <CppUTest/TestHarness.h>

using namespace auv;
using namespace auv::node;
using namespace auv::node::test;
using p::AckResult;
using p::CommandKind;
using p::NodeMode;

TEST_GROUP(NodeModes) {
  NodeBench b;
};

TEST(NodeModes, BootsIntoIdleWithAValidConfiguration) {
  CHECK_TRUE(b.node.mode() == NodeMode::Boot);
  NodeConfig c;
  c.path_id = path_id::kPaperSpiral;
  CHECK_TRUE(b.node.boot(c) == BootResult::kOk);
  CHECK_TRUE(b.node.mode() == NodeMode::Idle);
  LONGS_EQUAL(path_id::kPaperSpiral, b.node.path());
}

TEST(NodeModes, AnUnknownBootPathLeavesTheNodeInBootRefusingCommands) {
  NodeConfig c;
  c.path_id = 42;
  CHECK_TRUE(b.node.boot(c) == BootResult::kUnknownPath);
  CHECK_TRUE(b.node.mode() == NodeMode::Boot);
  const p::CmdAck ack = b.command(p::CmdMode{p::ModeRequest::Idle});
  CHECK_TRUE(ack.result == AckResult::RejectedInMode);
  // In BOOT a tick sends only the status, which says BOOT, and its seal.
  const TickOutput out = b.tick();
  LONGS_EQUAL(2, out.ids.size());
  LONGS_EQUAL(p::ids::kNodeSeal, out.ids[1]);
  LONGS_EQUAL(1, out.released);
  CHECK_TRUE(out.has_status);
  CHECK_TRUE(out.status.mode == NodeMode::Boot);
}

TEST(NodeModes, RunNeedsAPath) {
  b.boot(path_id::kNone);
  CHECK_TRUE(b.command(p::CmdMode{p::ModeRequest::Run}).result == AckResult::RejectedInMode);
  CHECK_TRUE(b.node.mode() == NodeMode::Idle);
  CHECK_TRUE(b.command(p::CmdPath{path_id::kPaperSpiral}).result == AckResult::Accepted);
  CHECK_TRUE(b.command(p::CmdMode{p::ModeRequest::Run}).result == AckResult::Accepted);
  CHECK_TRUE(b.node.mode() == NodeMode::Run);
}

TEST(NodeModes, AcksEchoTheCommandItsCounterAndArgument) {
  b.boot();
  b.send(p::CmdMode{p::ModeRequest::Idle});  // counter 1 (the stream's values start at 1)
  b.deliver();
  (void)b.collect();
  const p::CmdAck ack = b.command(p::CmdMode{p::ModeRequest::Abort});  // counter 2
  CHECK_TRUE(ack.command == CommandKind::Mode);
  LONGS_EQUAL(2, ack.command_counter);
  LONGS_EQUAL(static_cast<int>(p::ModeRequest::Abort), ack.argument);
  const p::CmdAck param = b.command(p::CmdParam{param::kSurgeRef, 1.25f});
  CHECK_TRUE(param.command == CommandKind::Param);
  CHECK_TRUE(param.result == AckResult::RejectedInMode);  // in ABORT
  DOUBLES_EQUAL(1.8, param.value, 1e-6);                  // the value in force
}

TEST(NodeModes, RunAbortIdleAndWhatEachRefuses) {
  b.boot();
  CHECK_TRUE(b.command(p::CmdMode{p::ModeRequest::Run}).result == AckResult::Accepted);
  CHECK_TRUE(b.command(p::CmdMode{p::ModeRequest::Run}).result == AckResult::Accepted);  // no-op
  // In RUN a CMD_PATH switches the flown path (test_mission_link.cpp); parameters wait.
  CHECK_TRUE(b.command(p::CmdPath{path_id::kPaperSpiral}).result == AckResult::Accepted);
  CHECK_TRUE(b.command(p::CmdParam{param::kGains, 0.0f}).result == AckResult::RejectedInMode);
  CHECK_TRUE(b.command(p::CmdMode{p::ModeRequest::Abort}).result == AckResult::Accepted);
  CHECK_TRUE(b.node.mode() == NodeMode::Abort);
  CHECK_TRUE(b.command(p::CmdPath{path_id::kPaperSpiral}).result == AckResult::RejectedInMode);
  CHECK_TRUE(b.command(p::CmdMode{p::ModeRequest::Run}).result == AckResult::RejectedInMode);
  const TickOutput aborted = b.tick_with_nav();
  CHECK_TRUE(aborted.status.mode == NodeMode::Abort);
  CHECK_TRUE(b.node.abort_reason() == auv::node::AbortReason::Operator);
  CHECK((aborted.status.fault_bits & p::fault::kFailsafe) != 0);
  // The way up (core/autopilot/ascent.hpp), not a stop at depth: the ascent's rpm, nose up.
  DOUBLES_EQUAL(auv::test::value(auv::core::AscentConfig{}.rpm), aborted.act.port_rpm, 0.5);
  CHECK(aborted.act.stern_plane_rad < 0.0);
  CHECK_TRUE(b.command(p::CmdMode{p::ModeRequest::Idle}).result == AckResult::Accepted);
  CHECK_TRUE(b.node.mode() == NodeMode::Idle);
  CHECK_TRUE(b.node.abort_reason() == auv::node::AbortReason::None);
}

TEST(NodeModes, IdleSendsNeutralCommandsAndTheWholeTickInOrder) {
  b.boot();
  // Tick 0: with the NODE_RX_*, NODE_HEALTH and NODE_AUTH counts, and (the stream's first group)
  // the sync of its freshness.
  const TickOutput out = b.tick_with_nav();
  const std::uint32_t expected[] = {
      p::ids::kActCommand,    p::ids::kTlmTracking,    p::ids::kTlmAdaptive, p::ids::kTlmSteering,
      p::ids::kTlmGuidance,   p::ids::kTlmHeading,     p::ids::kTlmControl,  p::ids::kNodeRxErrors,
      p::ids::kNodeRxContent, p::ids::kNodeRxSequence, p::ids::kNodeHealth,  p::ids::kNodeAuth,
      p::ids::kNodeStatus,    p::ids::kNodeFreshness,  p::ids::kNodeSeal};
  LONGS_EQUAL(15, out.ids.size());
  for (std::size_t i = 0; i < out.ids.size(); ++i) {
    LONGS_EQUAL(expected[i], out.ids[i]);
  }
  LONGS_EQUAL(14, out.released);  // everything but the seal, released by it
  CHECK_TRUE(out.status.mode == NodeMode::Idle);
  DOUBLES_EQUAL(0.0, out.act.port_rpm, 0.0);
  DOUBLES_EQUAL(0.0, out.act.starboard_rpm, 0.0);
  DOUBLES_EQUAL(0.0, out.act.rudder_rad, 0.0);
  DOUBLES_EQUAL(0.0, out.act.stern_plane_rad, 0.0);
  // NODE_RX_ERRORS once a second: not on ticks 1..9.
  for (int i = 1; i < 10; ++i) {
    CHECK_FALSE(b.tick_with_nav().has_rx_errors);
  }
  CHECK_TRUE(b.tick_with_nav().has_rx_errors);
}

TEST(NodeModes, RunStepsTheAutopilotAndRampsThePropellers) {
  b.boot();
  CHECK_TRUE(b.command(p::CmdMode{p::ModeRequest::Run}).result == AckResult::Accepted);
  const TickOutput first = b.tick_with_nav();
  CHECK_TRUE(first.status.mode == NodeMode::Run);
  DOUBLES_EQUAL(200.0, first.act.port_rpm, 0.5);  // 2000 rpm/s over 0.1 s from rest
  const TickOutput second = b.tick_with_nav();
  DOUBLES_EQUAL(400.0, second.act.port_rpm, 0.5);
  CHECK(second.guidance.progress_m < 1.0);  // the path starts from its beginning
}

TEST(NodeModes, IdleThenRunAgainStartsThePathFromItsBeginning) {
  b.boot();
  CHECK_TRUE(b.command(p::CmdMode{p::ModeRequest::Run}).result == AckResult::Accepted);
  for (int i = 0; i < 30; ++i) {
    (void)b.tick_with_nav();
  }
  CHECK_TRUE(b.command(p::CmdMode{p::ModeRequest::Idle}).result == AckResult::Accepted);
  const TickOutput idle = b.tick_with_nav();
  DOUBLES_EQUAL(0.0, idle.act.port_rpm, 0.0);
  CHECK_TRUE(b.command(p::CmdMode{p::ModeRequest::Run}).result == AckResult::Accepted);
  const TickOutput again = b.tick_with_nav();
  DOUBLES_EQUAL(200.0, again.act.port_rpm, 0.5);  // ramps from neutral again
}

TEST(NodeModes, UnknownPathsAndParametersAreNamedSo) {
  b.boot();
  const p::CmdAck path = b.command(p::CmdPath{7});
  CHECK_TRUE(path.result == AckResult::UnknownId);
  CHECK_TRUE(path.command == CommandKind::Path);
  LONGS_EQUAL(7, path.argument);
  LONGS_EQUAL(path_id::kPaperSpiral, b.node.path());  // unchanged
  CHECK_TRUE(b.command(p::CmdPath{path_id::kUploaded}).result == AckResult::UnknownId);  // empty
  CHECK_TRUE(b.command(p::CmdParam{99, 1.0f}).result == AckResult::UnknownId);
}

TEST(NodeModes, ParametersOutOfRangeChangeNothing) {
  b.boot();
  const p::CmdAck bad = b.command(p::CmdParam{param::kLookaheadFactor, 9.0f});
  CHECK_TRUE(bad.result == AckResult::ValueOutOfRange);
  DOUBLES_EQUAL(2.0, bad.value, 0.0);
  CHECK_TRUE(b.command(p::CmdParam{param::kController, 0.5f}).result == AckResult::ValueOutOfRange);
  DOUBLES_EQUAL(2.0, auv::test::value(b.node.autopilot().config().guidance.los.lookahead_factor),
                0.0);
}

TEST(NodeModes, AParameterReconfiguresTheAutopilotAndKeepsThePath) {
  b.boot();
  const p::CmdAck ack = b.command(p::CmdParam{param::kSurgeRef, 1.5f});
  CHECK_TRUE(ack.result == AckResult::Accepted);
  DOUBLES_EQUAL(1.5, ack.value, 0.0);
  DOUBLES_EQUAL(1.5, auv::test::value(b.node.autopilot().config().surge_ref_mps), 0.0);
  CHECK_TRUE(b.command(p::CmdParam{param::kController, 1.0f}).result == AckResult::Accepted);
  CHECK_TRUE(b.node.autopilot().config().controller == core::ControllerKind::kBaseline);
  CHECK_TRUE(b.node.autopilot().ready());  // the path survived the reconfiguration
  CHECK_TRUE(b.command(p::CmdMode{p::ModeRequest::Run}).result == AckResult::Accepted);
}

TEST(NodeModes, AReplayedCommandFrameIsNotExecutedTwice) {
  b.boot();
  const p::CanFrame run = b.tx.encode(p::CmdMode{p::ModeRequest::Abort}).frame;
  b.send_frame(run);
  b.send_frame(run);
  b.deliver();
  int acks = 0;
  for (const std::uint32_t id : b.collect().ids) {
    acks += id == p::ids::kCmdAck ? 1 : 0;
  }
  LONGS_EQUAL(1, acks);
  LONGS_EQUAL(1, b.node.rx_counters().repeated_counter);
}

TEST(NodeModes, AReplayedSealedCommandIsNotExecutedTwice) {
  b.boot();
  const p::CanFrame abort = b.tx.encode(p::CmdMode{p::ModeRequest::Abort}).frame;
  const p::SealFrames seal = b.tx.seal(p::ids::kCmdSeal);  // the stream's first: with a sync
  LONGS_EQUAL(2, seal.count);
  for (int i = 0; i < 2; ++i) {  // recorded and played again at once: a repeat
    b.send_frame(abort);
    for (const p::CanFrame& f : seal) {
      b.send_frame(f);
    }
  }
  b.deliver();
  (void)b.collect();
  // The played-back ABORT and CMD_FRESHNESS are held (and dropped at the next commit); the
  // seal, with the last group's bits and its sync spent, is a repeat.
  LONGS_EQUAL(1, b.node.rx_counters().repeated_counter);
  CHECK_TRUE(b.command(p::CmdMode{p::ModeRequest::Idle}).result == AckResult::Accepted);
  b.send_frame(abort);  // played again after a later command: stale, not executed
  for (const p::CanFrame& f : seal) {
    b.send_frame(f);
  }
  b.deliver();
  CHECK_TRUE(b.node.mode() == NodeMode::Idle);
  LONGS_EQUAL(1, b.node.rx_counters().skipped_counter);
}

TEST(NodeModes, AStrangersCommandWithACorrectCrcIsNeverExecuted) {
  b.boot();
  // ABORT with a correct CRC and the counter the operator's next command will carry, just
  // before it; then the operator's RUN and its seal: RUN is what happens.
  const std::uint8_t counter = b.tx.next_counter(p::ids::kCmdMode);
  b.send_frame(p::encode(p::CmdMode{p::ModeRequest::Abort}, counter).frame);
  const p::CmdAck ack = b.command(p::CmdMode{p::ModeRequest::Run});
  CHECK_TRUE(ack.result == AckResult::Accepted);
  LONGS_EQUAL(static_cast<int>(p::ModeRequest::Run), ack.argument);
  CHECK_TRUE(b.node.mode() == NodeMode::Run);
  LONGS_EQUAL(1, b.node.rx_counters().unsealed);
  // Alone, even with a seal of its own making (without the key its tag is a guess).
  b.send_frame(
      p::encode(p::CmdMode{p::ModeRequest::Abort}, b.tx.next_counter(p::ids::kCmdMode)).frame);
  b.send_frame(p::encode(p::CmdSeal{0, 1, 0xCAFE0Du}, b.tx.next_counter(p::ids::kCmdSeal)).frame);
  b.deliver();
  CHECK_TRUE(b.node.mode() == NodeMode::Run);
  LONGS_EQUAL(1, b.node.rx_counters().bad_seal);
}
