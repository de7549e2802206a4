// The node on a loopback bus in lockstep, for the no-allocation test and the node-tick
// benchmark: the bench side sends the six NAV frames of a NavSample and SYNC, the node
// handles them and ticks (SyncTickSource), the bench side reads back what the node sent.
// Fixed-size objects only: the harness itself never allocates.
#pragma once

#include <cstdint>

#include "firmware/core/autopilot/nav_sample.hpp"
#include "firmware/node/node.hpp"
#include "firmware/node/path_store.hpp"
#include "firmware/node/tick_source.hpp"
#include "firmware/protocol/protocol.hpp"
#include "hal/loopback/loopback_bus.hpp"
#include "hal/loopback/manual_clock.hpp"

namespace auv::test {

class NodeHarness {
 public:
  NodeHarness() : node_(bus_.b(), clock_), ticks_(node_, bus_.b(), clock_) {}
  NodeHarness(const NodeHarness&) = delete;
  NodeHarness& operator=(const NodeHarness&) = delete;

  /// BOOT -> IDLE on the paper spiral, then RUN (commanded over the bus, as the bench
  /// does); false when the node refused either.
  [[nodiscard]] bool start(const node::NodeParameters& parameters) {
    node::NodeConfig config;
    config.parameters = parameters;
    config.path_id = node::path_id::kPaperSpiral;
    if (node_.boot(config) != node::BootResult::kOk) {
      return false;
    }
    protocol::CmdMode run;
    run.mode = protocol::ModeRequest::Run;
    send(tx_.encode(run));
    (void)node_.handle(receive_one());
    drain();
    return node_.mode() == protocol::NodeMode::Run;
  }

  /// One lockstep tick on this navigation sample; the node's ACT command of that tick.
  protocol::ActCommand tick(const core::NavSample& nav) {
    send_nav(nav);
    protocol::Sync sync;
    sync.tick = tick_;
    send(tx_.encode(sync));
    clock_.advance(node::Node::kPeriod_us);
    (void)ticks_.service(clock_.now_us() + node::Node::kPeriod_us);
    ++tick_;
    return drain();
  }

  [[nodiscard]] const node::Node& node() const { return node_; }

 private:
  void send(const protocol::Encoded& e) { (void)bus_.a().send(e.frame); }

  protocol::CanFrame receive_one() {
    protocol::CanFrame frame;
    (void)bus_.b().receive(frame, clock_.now_us());
    return frame;
  }

  void send_nav(const core::NavSample& n) {
    protocol::NavPosition position;
    position.north_m = n.north_m;
    position.east_m = n.east_m;
    position.valid = n.valid;
    send(tx_.encode(position));
    protocol::NavDepth depth;
    depth.depth_m = n.depth_m;
    depth.valid = n.valid;
    send(tx_.encode(depth));
    protocol::NavAttitude attitude;
    attitude.roll_rad = n.roll_rad;
    attitude.pitch_rad = n.pitch_rad;
    attitude.yaw_rad = n.yaw_rad;
    attitude.valid = n.valid;
    send(tx_.encode(attitude));
    protocol::NavBodyVelocity velocity;
    velocity.u_mps = n.surge_mps;
    velocity.v_mps = n.sway_mps;
    velocity.w_mps = n.heave_mps;
    velocity.valid = n.valid;
    send(tx_.encode(velocity));
    protocol::NavBodyRates rates;
    rates.p_rps = n.roll_rate_rps;
    rates.q_rps = n.pitch_rate_rps;
    rates.r_rps = n.yaw_rate_rps;
    rates.valid = n.valid;
    send(tx_.encode(rates));
    protocol::NavGroundVelocity ground;
    ground.north_mps = n.ground_north_mps;
    ground.east_mps = n.ground_east_mps;
    ground.down_mps = n.ground_down_mps;
    ground.valid = n.valid;
    send(tx_.encode(ground));
  }

  // Everything the node sent; the last ACT_COMMAND among it.
  protocol::ActCommand drain() {
    protocol::ActCommand act;
    protocol::CanFrame frame;
    while (bus_.a().receive(frame, clock_.now_us()) == hal::IoStatus::kOk) {
      if (frame.id == protocol::ActCommand::kId) {
        const auto d = protocol::decode<protocol::ActCommand>(frame);
        if (d.ok()) {
          act = d.message;
        }
      }
    }
    return act;
  }

  hal::LoopbackBus bus_;
  hal::ManualClock clock_;
  node::Node node_;
  node::SyncTickSource ticks_;
  protocol::TxSequencer tx_;
  std::uint32_t tick_ = 0;
};

}  // namespace auv::test
