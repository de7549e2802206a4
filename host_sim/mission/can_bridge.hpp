// The simulator's side of the bus: it plays the vehicle's navigation unit, the actuator
// nodes and the operator. Navigation goes out as the six NAV frames (+ SYNC in lockstep)
// and their NAV_SEAL, each command with its CMD_SEAL; what comes back (ACT_COMMAND, the
// telemetry, NODE_STATUS, CMD_ACK) is used only once the node's NODE_SEAL has vouched for
// it (the receive rule of protocol/rx_checker.hpp, the same as the node's), then decoded
// into the autopilot output the log and the metrics use. The same code runs over the
// in-process loopback and over SocketCAN, so both runs see the same frames.
#pragma once

#include <cstdint>
#include <string>

#include "firmware/core/autopilot/autopilot.hpp"
#include "firmware/node/mission_window.hpp"
#include "firmware/protocol/messages.hpp"
#include "firmware/protocol/rx_checker.hpp"
#include "firmware/protocol/tx_sequencer.hpp"
#include "hal/can_bus.hpp"
#include "hal/clock.hpp"

namespace auv::sim {

/// NODE_STATUS, the NODE_RX_* and NODE_AUTH counts as last received.
struct NodeReport {
  protocol::NodeMode mode = protocol::NodeMode::Boot;
  std::uint8_t fault_bits = 0;
  std::uint32_t cycle_time_us = 0;
  std::uint32_t max_cycle_time_us = 0;
  std::uint32_t overruns = 0;
  protocol::RxReport rx{};
  bool rx_report = false;     ///< the NODE_RX_* reports came in this reply (once a second)
  protocol::NodeAuth auth{};  ///< NODE_AUTH: the transfer's refused requests
  bool auth_report = false;   ///< NODE_AUTH came in this reply (once a second)
  protocol::AbortReason abort_reason = protocol::AbortReason::None;  ///< NODE_ABORT, in ABORT
  protocol::AscentPhase ascent = protocol::AscentPhase::Controlled;
};

/// What the node said in one tick (or, in real time, most recently).
struct NodeReply {
  core::AutopilotOutput autopilot;  ///< command from ACT_COMMAND, telemetry from TLM_*
  NodeReport node;
  bool status_received = false;  ///< NODE_STATUS came: the node's tick is complete
};

struct CommandOutcome {
  bool answered = false;  ///< an ack for it came
  protocol::AckResult result = protocol::AckResult::Accepted;
  float value = 0.0f;  ///< the ack's value (a parameter as applied)
};

class CanBridge {
 public:
  /// clock: the time base of the bus's receive deadlines (wall time over SocketCAN); key and
  /// freshness: the bus key and where this side's freshness survives (docs/security.md).
  /// Contract: all outlive the bridge.
  CanBridge(hal::CanBus& bus, hal::Clock& clock, const crypto::CmacKey& key,
            hal::FreshnessStore& freshness);

  /// Filters the bus to the node's frames. false: the bus refused.
  [[nodiscard]] bool listen();
  /// The bus under the bridge (the mission upload talks ISO-TP on it; listen() after).
  [[nodiscard]] hal::CanBus& bus() { return bus_; }

  /// Sends a command and waits for its acknowledgement, sending it again (a fresh counter)
  /// after each timeout, up to attempts times.
  CommandOutcome command(const protocol::CmdMode& m, int attempts, hal::Micros timeout_us);
  CommandOutcome command(const protocol::CmdPath& m, int attempts, hal::Micros timeout_us);
  CommandOutcome command(const protocol::CmdParam& m, int attempts, hal::Micros timeout_us);

  /// The seven NAV frames of a navigation sample (north and east from origin), and SYNC: both join
  /// the open NAV_SEAL group, which the next wait (await_tick, collect_until, a command) seals
  /// first. Returns the sample as those frames carry it (as_received, from the frames sent).
  core::NavSample send_navigation(const core::NavSample& nav, node::GridOrigin origin);
  void send_sync(std::uint32_t tick);

  /// Lockstep: collects the node's frames until NODE_STATUS (then true) or the timeout.
  [[nodiscard]] bool await_tick(NodeReply& reply, hal::Micros timeout_us);

  /// Real time: folds whatever arrives until deadline_us into reply (the latest of each).
  void collect_until(NodeReply& reply, hal::Micros deadline_us);

  /// What the node receives for a sample: the sample through the wire's quantisation.
  [[nodiscard]] static core::NavSample as_received(const core::NavSample& nav,
                                                   node::GridOrigin origin);

  [[nodiscard]] const protocol::RxCounters& rx_counters() const { return checker_.counters(); }

 private:
  template <class M>
  CommandOutcome send_command(const M& m, protocol::CommandKind kind, int attempts,
                              hal::Micros timeout_us);
  template <class M>
  void send(const M& m);
  void send_frame(const hal::CanFrame& frame);
  /// Sends the seal of seal_id's open group, if it has frames (with the stream's
  /// *_FRESHNESS frame, and a request for the node's stream when this side is behind on it).
  void seal(std::uint16_t seal_id);
  /// Checks one frame; the frames a NODE_SEAL releases are decoded into reply, an
  /// acknowledgement into last_ack_.
  void absorb(const hal::CanFrame& frame, NodeReply& reply);
  void apply(const protocol::CommittedFrame& frame, NodeReply& reply);

  hal::CanBus& bus_;
  hal::Clock& clock_;
  protocol::TxSequencer sequencer_;
  protocol::RxChecker checker_;
  bool ack_seen_ = false;
  protocol::CmdAck last_ack_{};
};

}  // namespace auv::sim
