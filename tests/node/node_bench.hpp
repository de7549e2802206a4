// A node on a loopback bus with a manual clock, and the simulator's end of the bus: send
// commands and navigation (sealed, as auv-sim does), run ticks, read back what the node
// sent through a receive checker, as auv-sim does: only what a NODE_SEAL released counts.
#pragma once

#include <cstdint>
#include <vector>

#include "firmware/core/guidance/paper_mission.hpp"
#include "firmware/node/can_navigation_input.hpp"
#include "firmware/node/node.hpp"
#include "firmware/protocol/codec.hpp"
#include "firmware/protocol/rx_checker.hpp"
#include "firmware/protocol/tx_sequencer.hpp"
#include "hal/loopback/loopback_bus.hpp"
#include "hal/loopback/manual_clock.hpp"
#include "hal/loopback/ram_freshness_store.hpp"
#include "tests/support/bus_key.hpp"

namespace auv::node::test {

namespace p = protocol;

/// What the node sent during one tick.
struct TickOutput {
  std::vector<std::uint32_t> ids;  ///< in the order sent
  std::size_t released =
      0;  ///< frames a NODE_SEAL released (all but the seals: ids.size() - seals)
  p::ActCommand act{};
  p::NodeStatus status{};
  p::TlmGuidance guidance{};
  p::TlmTracking tracking{};
  p::RxReport rx{};  ///< NODE_RX_ERRORS, NODE_RX_CONTENT, NODE_RX_SEQUENCE
  p::NodeHealth health{};
  p::NodeAuth auth{};
  bool has_act = false;
  bool has_status = false;
  bool has_rx_errors = false;  ///< the three NODE_RX_* came (every tenth tick)
  bool has_health = false;     ///< NODE_HEALTH came (every tenth tick)
  bool has_auth = false;       ///< NODE_AUTH came (every tenth tick)
};

/// The vehicle at the paper mission's start pose, at rest, every part valid.
inline core::NavSample start_pose_nav() {
  const core::guidance::StartPose pose = core::guidance::paper_start_pose();
  core::NavSample n;
  n.north_m = pose.position.north_m;
  n.east_m = pose.position.east_m;
  n.depth_m = pose.position.down_m;
  n.yaw_rad = pose.heading_rad;
  n.valid = true;  // at rest: the speed law asks for full thrust, the ramp shows each step
  return n;
}

class NodeBench {
 public:
  hal::LoopbackBus bus;
  hal::ManualClock clock{1'000'000};
  hal::RamFreshnessStore node_freshness;  ///< the node's store (survives a "reboot")
  hal::RamFreshnessStore sim_freshness;   ///< the simulator's
  auv::test::TestKeys node_keys;          ///< the node's key ring (rotations land in its store)
  Node node{bus.b(), clock, node_keys.ring, node_freshness};
  p::TxSequencer tx{auv::test::test_bus_key(), sim_freshness, p::Node::Sim};
  p::RxChecker sim_rx{auv::test::test_bus_key(), sim_freshness,
                      p::Node::Sim};  ///< the simulator's receive side
  std::uint32_t tick_index = 0;

  NodeBench() { (void)bus.b().set_filters(kNodeFilters); }

  void boot(std::uint8_t path = path_id::kPaperSpiral) {
    NodeConfig c;
    c.path_id = path;
    (void)node.boot(c);
  }
  void boot(const NodeConfig& c) { (void)node.boot(c); }

  template <class M>
  void send(const M& m) {
    (void)bus.a().send(tx.encode(m).frame);
  }
  void send_frame(const p::CanFrame& f) { (void)bus.a().send(f); }

  /// Sends the seals of the open groups (commands, then navigation and SYNC).
  void seal() {
    for (const std::uint16_t id : {p::ids::kCmdSeal, p::ids::kNavSeal}) {
      if (tx.pending(id)) {
        for (const p::CanFrame& f : tx.seal(id)) {
          send_frame(f);
        }
      }
    }
  }

  /// Seals what was sent, then the node handles everything sent to it so far.
  void deliver() {
    seal();
    p::CanFrame f;
    while (bus.b().receive(f, 0) == hal::IoStatus::kOk) {
      (void)node.handle(f);
    }
  }

  /// Sends a command, lets the node handle it, returns its ack (result Accepted and command
  /// kind Mode with counter 15 when none came, which no test expects).
  template <class M>
  p::CmdAck command(const M& m) {
    send(m);
    deliver();
    p::CmdAck ack{};
    ack.command_counter = 15;
    p::CanFrame f;
    while (bus.a().receive(f, 0) == hal::IoStatus::kOk) {
      if (sim_rx.check(f) != p::RxStatus::kOk) {
        continue;
      }
      for (const p::CanFrame& c : sim_rx.committed()) {
        if (c.id == p::ids::kCmdAck) {
          ack = p::decode<p::CmdAck>(c).message;
        }
      }
    }
    return ack;
  }

  void send_nav(const core::NavSample& n) {
    encode_navigation(tx, n, origin_north_km, origin_east_km,
                      [this](const p::CanFrame& f) { send_frame(f); });
  }
  /// The grid point the navigation sent is relative to (NAV_ORIGIN).
  std::int32_t origin_north_km = 0;
  std::int32_t origin_east_km = 0;

  /// One tick at node time tick_index * 100 ms, as a SYNC would start it.
  TickOutput tick(hal::Micros cycle_us = 0) {
    deliver();
    TickTime t;
    t.node_time_us = static_cast<hal::Micros>(tick_index) * Node::kPeriod_us;
    t.index = tick_index++;
    t.started_us = clock.now_us() - cycle_us;
    node.tick(t);
    return collect();
  }

  /// A tick with the start-pose navigation sent first.
  TickOutput tick_with_nav() {
    send_nav(start_pose_nav());
    return tick();
  }

  TickOutput collect() {
    TickOutput out;
    p::CanFrame f;
    while (bus.a().receive(f, 0) == hal::IoStatus::kOk) {
      out.ids.push_back(f.id);
      if (sim_rx.check(f) != p::RxStatus::kOk) {
        continue;
      }
      for (const p::CanFrame& c : sim_rx.committed()) {
        ++out.released;
        take(c, out);
      }
    }
    return out;
  }

  static void take(const p::CanFrame& f, TickOutput& out) {
    switch (f.id) {
      case p::ids::kActCommand:
        out.act = p::decode<p::ActCommand>(f).message;
        out.has_act = true;
        break;
      case p::ids::kNodeStatus:
        out.status = p::decode<p::NodeStatus>(f).message;
        out.has_status = true;
        break;
      case p::ids::kTlmGuidance:
        out.guidance = p::decode<p::TlmGuidance>(f).message;
        break;
      case p::ids::kTlmTracking:
        out.tracking = p::decode<p::TlmTracking>(f).message;
        break;
      case p::ids::kNodeRxErrors:
        out.rx.errors = p::decode<p::NodeRxErrors>(f).message;
        out.has_rx_errors = true;
        break;
      case p::ids::kNodeRxContent:
        out.rx.content = p::decode<p::NodeRxContent>(f).message;
        break;
      case p::ids::kNodeRxSequence:
        out.rx.sequence = p::decode<p::NodeRxSequence>(f).message;
        break;
      case p::ids::kNodeHealth:
        out.health = p::decode<p::NodeHealth>(f).message;
        out.has_health = true;
        break;
      case p::ids::kNodeAuth:
        out.auth = p::decode<p::NodeAuth>(f).message;
        out.has_auth = true;
        break;
      default:
        break;
    }
  }
};

}  // namespace auv::node::test
