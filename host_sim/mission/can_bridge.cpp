// Navigation out, actuator commands and telemetry in.
#include "host_sim/mission/can_bridge.hpp"

#include <array>
#include <optional>

#include "firmware/core/math.hpp"
#include "firmware/node/can_navigation_input.hpp"
#include "firmware/node/hal_conversions.hpp"
#include "firmware/node/telemetry_frames.hpp"
#include "firmware/protocol/codec.hpp"

namespace auv::sim {
namespace {

namespace p = protocol;

/// The node's frames: CMD_ACK, ACT_COMMAND, NODE_STATUS, NODE_RX_*, NODE_ABORT, NODE_HEALTH
/// 0x200..0x205, TLM and NODE_SEAL 0x300..0x307.
constexpr std::array<hal::CanFilter, 4> kSimFilters{{
    {0x048, 0x7FF},
    {0x100, 0x7FF},
    {0x200, 0x7F8},
    {0x300, 0x7F8},
}};

}  // namespace

CanBridge::CanBridge(hal::CanBus& bus, hal::Clock& clock, const crypto::CmacKey& key,
                     hal::FreshnessStore& freshness)
    : bus_(bus),
      clock_(clock),
      sequencer_(key, freshness, p::Node::Sim),
      checker_(key, freshness, p::Node::Sim) {}

bool CanBridge::listen() {
  return bus_.set_filters(kSimFilters) == hal::IoStatus::kOk;
}

template <class M>
void CanBridge::send(const M& m) {
  send_frame(sequencer_.encode(m).frame);
}

void CanBridge::send_frame(const hal::CanFrame& frame) {
  // Over SocketCAN a full transmit queue drains within a frame time: ask again briefly.
  for (int i = 0; i < 100 && bus_.send(frame) == hal::IoStatus::kLater; ++i) {
    clock_.sleep_until(clock_.now_us() + 200);
  }
}

void CanBridge::seal(std::uint16_t seal_id) {
  if (!sequencer_.pending(seal_id)) {
    return;  // the simulator's groups go every tick (NAV) or with a command: no group alone
  }
  if (const std::optional<std::uint32_t> floor = checker_.request(p::Stream::Node)) {
    sequencer_.ask(p::Stream::Node, *floor);
  }
  for (const p::CanFrame& frame : sequencer_.seal(seal_id)) {
    send_frame(frame);
  }
}

core::NavSample CanBridge::send_navigation(const core::NavSample& nav, node::GridOrigin origin) {
  node::CanNavigationInput input;
  node::encode_navigation(sequencer_, nav, origin.north_km, origin.east_km,
                          [&](const p::CanFrame& f) {
                            send_frame(f);
                            (void)input.accept(f);
                          });
  core::NavSample out = node::to_core(input.take().sample);
  out.time_s = nav.time_s;
  return out;
}

void CanBridge::send_sync(std::uint32_t tick) {
  send(p::Sync{tick});
}

core::NavSample CanBridge::as_received(const core::NavSample& nav, node::GridOrigin origin) {
  const node::NavMessages f = node::nav_messages(nav, origin.north_km, origin.east_km);
  node::CanNavigationInput input;
  (void)input.accept(p::encode(f.origin, 0).frame);
  (void)input.accept(p::encode(f.position, 0).frame);
  (void)input.accept(p::encode(f.depth, 0).frame);
  (void)input.accept(p::encode(f.attitude, 0).frame);
  (void)input.accept(p::encode(f.velocity, 0).frame);
  (void)input.accept(p::encode(f.rates, 0).frame);
  (void)input.accept(p::encode(f.ground, 0).frame);
  core::NavSample out = node::to_core(input.take().sample);
  out.time_s = nav.time_s;
  return out;
}

void CanBridge::absorb(const hal::CanFrame& frame, NodeReply& reply) {
  if (checker_.check(frame) != p::RxStatus::kOk) {
    return;  // held for its seal, or refused (counted in rx_counters())
  }
  for (const p::CommittedFrame& f : checker_.committed()) {
    apply(f, reply);
  }
}

void CanBridge::apply(const p::CommittedFrame& frame, NodeReply& reply) {
  core::AutopilotTelemetry& t = reply.autopilot.telemetry;
  switch (frame.frame().id) {
    case p::ids::kActCommand: {
      const p::ActCommand m = p::decode<p::ActCommand>(frame).message;
      reply.autopilot.command = {m.port_rpm, m.starboard_rpm, m.rudder_rad, m.stern_plane_rad};
      break;
    }
    case p::ids::kTlmTracking:
      node::apply(p::decode<p::TlmTracking>(frame).message, t);
      break;
    case p::ids::kTlmAdaptive:
      node::apply(p::decode<p::TlmAdaptive>(frame).message, t);
      break;
    case p::ids::kTlmSteering:
      node::apply(p::decode<p::TlmSteering>(frame).message, t);
      break;
    case p::ids::kTlmGuidance:
      node::apply(p::decode<p::TlmGuidance>(frame).message, t);
      reply.autopilot.status =
          t.complete ? core::AutopilotStatus::kComplete : core::AutopilotStatus::kOk;
      break;
    case p::ids::kTlmHeading:
      node::apply(p::decode<p::TlmHeading>(frame).message, t);
      break;
    case p::ids::kTlmControl:
      node::apply(p::decode<p::TlmControl>(frame).message, t);
      break;
    case p::ids::kNodeRxErrors:
      reply.node.rx.errors = p::decode<p::NodeRxErrors>(frame).message;
      break;
    case p::ids::kNodeRxContent:
      reply.node.rx.content = p::decode<p::NodeRxContent>(frame).message;
      break;
    case p::ids::kNodeRxSequence:
      reply.node.rx.sequence = p::decode<p::NodeRxSequence>(frame).message;
      reply.node.rx_report = true;  // the last of the three, in the group's id order
      break;
    case p::ids::kNodeAuth:
      reply.node.auth = p::decode<p::NodeAuth>(frame).message;
      reply.node.auth_report = true;
      break;
    case p::ids::kNodeFreshness: {
      // A sync served the checker; a request asks this side's stream to go on above it.
      const p::NodeFreshness m = p::decode<p::NodeFreshness>(frame).message;
      if (m.kind == p::FreshnessKind::Request && m.stream != p::Stream::Node) {
        sequencer_.raise(m.stream, m.value);
      }
      break;
    }
    case p::ids::kNodeStatus: {
      const p::NodeStatus m = p::decode<p::NodeStatus>(frame).message;
      reply.node.mode = m.mode;
      reply.node.fault_bits = m.fault_bits;
      reply.node.cycle_time_us = m.cycle_time_us;
      reply.node.max_cycle_time_us = m.max_cycle_time_us;
      reply.node.overruns = m.overruns;
      reply.status_received = true;
      // NODE_ABORT follows in the group's order (ascending id) when the node is in ABORT.
      reply.node.abort_reason = p::AbortReason::None;
      reply.node.ascent = p::AscentPhase::Controlled;
      break;
    }
    case p::ids::kNodeAbort: {
      const p::NodeAbort m = p::decode<p::NodeAbort>(frame).message;
      reply.node.abort_reason = m.reason;
      reply.node.ascent = m.ascent;
      break;
    }
    case p::ids::kCmdAck:
      last_ack_ = p::decode<p::CmdAck>(frame).message;
      ack_seen_ = true;
      break;
    default:
      break;
  }
}

template <class M>
CommandOutcome CanBridge::send_command(const M& m, p::CommandKind kind, int attempts,
                                       hal::Micros timeout_us) {
  NodeReply scratch;  // frames of a running node while we wait; not this tick's
  seal(p::ids::kNavSeal);
  for (int attempt = 0; attempt < attempts; ++attempt) {
    const std::uint8_t counter = sequencer_.next_counter(M::kId);
    send(m);
    seal(p::ids::kCmdSeal);
    const hal::Micros deadline_us = clock_.now_us() + timeout_us;
    hal::CanFrame frame;
    while (bus_.receive(frame, deadline_us) == hal::IoStatus::kOk) {
      ack_seen_ = false;
      absorb(frame, scratch);
      if (ack_seen_ && last_ack_.command == kind && last_ack_.command_counter == counter) {
        return {true, last_ack_.result, last_ack_.value};
      }
    }
  }
  return {};
}

CommandOutcome CanBridge::command(const p::CmdMode& m, int attempts, hal::Micros timeout_us) {
  return send_command(m, p::CommandKind::Mode, attempts, timeout_us);
}
CommandOutcome CanBridge::command(const p::CmdPath& m, int attempts, hal::Micros timeout_us) {
  return send_command(m, p::CommandKind::Path, attempts, timeout_us);
}
CommandOutcome CanBridge::command(const p::CmdParam& m, int attempts, hal::Micros timeout_us) {
  return send_command(m, p::CommandKind::Param, attempts, timeout_us);
}

bool CanBridge::await_tick(NodeReply& reply, hal::Micros timeout_us) {
  seal(p::ids::kNavSeal);
  reply.status_received = false;
  const hal::Micros deadline_us = clock_.now_us() + timeout_us;
  hal::CanFrame frame;
  while (bus_.receive(frame, deadline_us) == hal::IoStatus::kOk) {
    absorb(frame, reply);
    if (reply.status_received) {
      return true;
    }
  }
  return false;
}

void CanBridge::collect_until(NodeReply& reply, hal::Micros deadline_us) {
  seal(p::ids::kNavSeal);
  hal::CanFrame frame;
  while (clock_.now_us() < deadline_us) {
    const hal::IoStatus status = bus_.receive(frame, deadline_us);
    if (status == hal::IoStatus::kOk) {
      absorb(frame, reply);
    } else if (status == hal::IoStatus::kError) {
      clock_.sleep_until(deadline_us);  // the bus failed: do not spin; the caller's watchdog
    }                                   // (the node's) sees the silence
  }
}

}  // namespace auv::sim
