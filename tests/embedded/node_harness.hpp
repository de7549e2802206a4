// The node (on either core) on a loopback bus in lockstep, for the no-allocation test and the
// node-tick benchmark: the bench side sends the six NAV frames of a NavSample and SYNC, the node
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
#include "hal/loopback/ram_freshness_store.hpp"
#include "tests/support/bus_key.hpp"

namespace auv::test {

/// N: the node (node::Node of the build this is compiled for).
template <class N>
class BasicNodeHarness {
 public:
  BasicNodeHarness()
      : node_(bus_.b(), clock_, keys_.ring, node_freshness_),
        ticks_(node_, bus_.b(), clock_),
        tx_(test_bus_key(), bench_freshness_, protocol::Node::Sim) {}
  BasicNodeHarness(const BasicNodeHarness&) = delete;
  BasicNodeHarness& operator=(const BasicNodeHarness&) = delete;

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
    send(tx_.seal(protocol::ids::kCmdSeal));
    protocol::CanFrame frame;
    while (bus_.b().receive(frame, clock_.now_us()) == hal::IoStatus::kOk) {
      (void)node_.handle(frame);
    }
    drain();
    return node_.mode() == protocol::NodeMode::Run;
  }

  /// One lockstep tick on this navigation sample; the node's ACT command of that tick.
  protocol::ActCommand tick(const core::NavSample& nav) {
    send_nav(nav);
    protocol::Sync sync;
    sync.tick = tick_;
    send(tx_.encode(sync));
    send(tx_.seal(protocol::ids::kNavSeal));
    clock_.advance(node::Node::kPeriod_us);
    (void)ticks_.service(clock_.now_us() + node::Node::kPeriod_us);
    ++tick_;
    return drain();
  }

  [[nodiscard]] const N& node() const { return node_; }
  /// The last ACT_COMMAND frame the node sent, as it went on the bus.
  [[nodiscard]] const protocol::CanFrame& last_act_frame() const { return act_frame_; }

 private:
  void send(const protocol::Encoded& e) { (void)bus_.a().send(e.frame); }
  void send(const protocol::SealFrames& frames) {
    for (const protocol::CanFrame& f : frames) {
      (void)bus_.a().send(f);
    }
  }

  void send_nav(const core::NavSample& n) {
    node::encode_navigation(tx_, n, 0, 0,
                            [this](const protocol::CanFrame& f) { (void)bus_.a().send(f); });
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
          act_frame_ = frame;
        }
      }
    }
    return act;
  }

  hal::LoopbackBus bus_;
  hal::ManualClock clock_;
  hal::RamFreshnessStore node_freshness_;
  TestKeys keys_;
  hal::RamFreshnessStore bench_freshness_;
  N node_;
  node::BasicSyncTickSource<N> ticks_;
  protocol::TxSequencer tx_;
  std::uint32_t tick_ = 0;
  protocol::CanFrame act_frame_{};
};

using NodeHarness = BasicNodeHarness<node::Node>;

}  // namespace auv::test
