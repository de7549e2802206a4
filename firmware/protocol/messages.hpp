// Typed messages: one struct per table entry, fields in SI units named with their unit.
//
// Each struct names its CAN id (kId) and lists its fields in table order in visit(); the
// codec (codec.hpp) moves them through the table's scaling, and checks at compile time that
// the fields match the table's signals in number and kind. Defaults are valid wire values.
#pragma once

#include <cstdint>

#include "firmware/protocol/enums.hpp"
#include "firmware/protocol/table.hpp"

namespace auv::protocol {

// ---- operator -> node ---------------------------------------------------------------

struct CmdMode {
  static constexpr std::uint16_t kId = ids::kCmdMode;
  ModeRequest mode = ModeRequest::Idle;
  template <class Self, class F>
  static constexpr void visit(Self& m, F&& f) {
    f(m.mode);
  }
};

struct CmdPath {
  static constexpr std::uint16_t kId = ids::kCmdPath;
  std::uint8_t path_id = 0;
  PathSwitch when = PathSwitch::AtOnce;  ///< in RUN only
  template <class Self, class F>
  static constexpr void visit(Self& m, F&& f) {
    f(m.path_id);
    f(m.when);
  }
};

struct CmdParam {
  static constexpr std::uint16_t kId = ids::kCmdParam;
  std::uint8_t param_id = 0;
  float value = 0.0f;  ///< [the parameter's unit]
  template <class Self, class F>
  static constexpr void visit(Self& m, F&& f) {
    f(m.param_id);
    f(m.value);
  }
};

struct CmdAck {
  static constexpr std::uint16_t kId = ids::kCmdAck;
  AckResult result = AckResult::Accepted;
  CommandKind command = CommandKind::Mode;
  std::uint8_t command_counter = 0;  ///< E2E counter of the answered frame
  std::uint8_t argument = 0;         ///< requested mode, path id or param id
  float value = 0.0f;                ///< parameter value as applied
  template <class Self, class F>
  static constexpr void visit(Self& m, F&& f) {
    f(m.result);
    f(m.command);
    f(m.command_counter);
    f(m.argument);
    f(m.value);
  }
};

/// A stream's sync or request (docs/security.md, "Freshness"): CMD_FRESHNESS, NAV_FRESHNESS,
/// NODE_FRESHNESS, one per group, sent by the sequencer itself (tx_sequencer.hpp).
template <std::uint16_t Id>
struct FreshnessMessage {
  static constexpr std::uint16_t kId = Id;
  FreshnessKind kind = FreshnessKind::Sync;
  Stream stream = Stream::Cmd;
  std::uint32_t value = 0;
  template <class Self, class F>
  static constexpr void visit(Self& m, F&& f) {
    f(m.kind);
    f(m.stream);
    f(m.value);
  }
};
using CmdFreshness = FreshnessMessage<ids::kCmdFreshness>;
using NavFreshness = FreshnessMessage<ids::kNavFreshness>;
using NodeFreshness = FreshnessMessage<ids::kNodeFreshness>;

// ---- simulator (vehicle sensors) -> node ------------------------------------------------

struct Sync {
  static constexpr std::uint16_t kId = ids::kSync;
  std::uint32_t tick = 0;
  template <class Self, class F>
  static constexpr void visit(Self& m, F&& f) {
    f(m.tick);
  }
};

/// The farthest north or east of NAV_ORIGIN's grid point NAV_POSITION carries (s24 at 1 mm;
/// table_checks.cpp holds it to the table). Beyond it the codec would saturate and the node
/// would fly a position that is not the vehicle's: nav_messages sends such a sample with its
/// position marked invalid. The navigation moves the origin long before (within 1.5 km).
inline constexpr float kNavPositionLimit_m = 8388.607f;

struct NavPosition {
  static constexpr std::uint16_t kId = ids::kNavPosition;
  float north_m = 0.0f;  ///< [m] local NED, from NAV_ORIGIN's grid point
  float east_m = 0.0f;   ///< [m]
  bool valid = false;
  template <class Self, class F>
  static constexpr void visit(Self& m, F&& f) {
    f(m.valid);
    f(m.north_m);
    f(m.east_m);
  }
};

/// The point of the 1 km grid, in mission coordinates, that NAV_POSITION is relative to
/// (docs/protocol.md "Survey range"): the navigation moves it with the vehicle, so that
/// NAV_POSITION's +-8.4 km and both cores' ranges hold a mission of +-1,000 km and more.
struct NavOrigin {
  static constexpr std::uint16_t kId = ids::kNavOrigin;
  float north_km = 0.0f;  ///< [km] whole
  float east_km = 0.0f;   ///< [km] whole
  bool valid = false;
  template <class Self, class F>
  static constexpr void visit(Self& m, F&& f) {
    f(m.valid);
    f(m.north_km);
    f(m.east_km);
  }
};

struct NavDepth {
  static constexpr std::uint16_t kId = ids::kNavDepth;
  float depth_m = 0.0f;  ///< [m] down positive
  bool valid = false;
  template <class Self, class F>
  static constexpr void visit(Self& m, F&& f) {
    f(m.valid);
    f(m.depth_m);
  }
};

struct NavAttitude {
  static constexpr std::uint16_t kId = ids::kNavAttitude;
  float roll_rad = 0.0f;   ///< [rad] (-pi, pi]
  float pitch_rad = 0.0f;  ///< [rad] [-pi/2, pi/2], nose up positive
  float yaw_rad = 0.0f;    ///< [rad] (-pi, pi], from north, clockwise
  bool valid = false;
  template <class Self, class F>
  static constexpr void visit(Self& m, F&& f) {
    f(m.valid);
    f(m.roll_rad);
    f(m.pitch_rad);
    f(m.yaw_rad);
  }
};

struct NavBodyVelocity {
  static constexpr std::uint16_t kId = ids::kNavBodyVelocity;
  float u_mps = 0.0f;  ///< [m/s] surge
  float v_mps = 0.0f;  ///< [m/s] sway
  float w_mps = 0.0f;  ///< [m/s] heave
  bool valid = false;
  template <class Self, class F>
  static constexpr void visit(Self& m, F&& f) {
    f(m.valid);
    f(m.u_mps);
    f(m.v_mps);
    f(m.w_mps);
  }
};

struct NavBodyRates {
  static constexpr std::uint16_t kId = ids::kNavBodyRates;
  float p_rps = 0.0f;  ///< [rad/s] roll rate
  float q_rps = 0.0f;  ///< [rad/s] pitch rate
  float r_rps = 0.0f;  ///< [rad/s] yaw rate
  bool valid = false;
  template <class Self, class F>
  static constexpr void visit(Self& m, F&& f) {
    f(m.valid);
    f(m.p_rps);
    f(m.q_rps);
    f(m.r_rps);
  }
};

struct NavGroundVelocity {
  static constexpr std::uint16_t kId = ids::kNavGroundVelocity;
  float north_mps = 0.0f;  ///< [m/s]
  float east_mps = 0.0f;   ///< [m/s]
  float down_mps = 0.0f;   ///< [m/s]
  bool valid = false;
  template <class Self, class F>
  static constexpr void visit(Self& m, F&& f) {
    f(m.valid);
    f(m.north_mps);
    f(m.east_mps);
    f(m.down_mps);
  }
};

// ---- node -> simulator (actuator nodes, operator) ------------------------------------------

struct ActCommand {
  static constexpr std::uint16_t kId = ids::kActCommand;
  float port_rpm = 0.0f;         ///< [rpm]
  float starboard_rpm = 0.0f;    ///< [rpm]
  float rudder_rad = 0.0f;       ///< [rad]
  float stern_plane_rad = 0.0f;  ///< [rad]
  template <class Self, class F>
  static constexpr void visit(Self& m, F&& f) {
    f(m.port_rpm);
    f(m.starboard_rpm);
    f(m.rudder_rad);
    f(m.stern_plane_rad);
  }
};

struct NodeStatus {
  static constexpr std::uint16_t kId = ids::kNodeStatus;
  NodeMode mode = NodeMode::Boot;
  std::uint8_t fault_bits = 0;  ///< fault::k* bits
  std::uint32_t cycle_time_us = 0;
  std::uint32_t max_cycle_time_us = 0;
  std::uint32_t overruns = 0;
  template <class Self, class F>
  static constexpr void visit(Self& m, F&& f) {
    f(m.mode);
    f(m.fault_bits);
    f(m.cycle_time_us);
    f(m.max_cycle_time_us);
    f(m.overruns);
  }
};

/// Receive counts modulo 65536 (a receiver sampling them at 1 Hz takes differences mod
/// 65536; a 500 kbit/s bus carries fewer than 11000 frames per second).
struct NodeRxErrors {
  static constexpr std::uint16_t kId = ids::kNodeRxErrors;
  std::uint16_t unknown_id = 0;
  std::uint16_t wrong_dlc = 0;
  std::uint16_t bad_crc = 0;
  template <class Self, class F>
  static constexpr void visit(Self& m, F&& f) {
    f(m.unknown_id);
    f(m.wrong_dlc);
    f(m.bad_crc);
  }
};

struct NodeRxContent {
  static constexpr std::uint16_t kId = ids::kNodeRxContent;
  std::uint16_t out_of_range = 0;
  std::uint16_t unsealed = 0;
  std::uint16_t bad_seal = 0;
  template <class Self, class F>
  static constexpr void visit(Self& m, F&& f) {
    f(m.out_of_range);
    f(m.unsealed);
    f(m.bad_seal);
  }
};

struct NodeRxSequence {
  static constexpr std::uint16_t kId = ids::kNodeRxSequence;
  std::uint16_t repeated_counter = 0;
  std::uint16_t skipped_counter = 0;
  std::uint16_t accepted = 0;
  template <class Self, class F>
  static constexpr void visit(Self& m, F&& f) {
    f(m.repeated_counter);
    f(m.skipped_counter);
    f(m.accepted);
  }
};

struct NodeAbort {
  static constexpr std::uint16_t kId = ids::kNodeAbort;
  AbortReason reason = AbortReason::None;
  AscentPhase ascent = AscentPhase::Controlled;
  template <class Self, class F>
  static constexpr void visit(Self& m, F&& f) {
    f(m.reason);
    f(m.ascent);
  }
};

/// Counters since start, sent modulo their width (the receiver takes differences).
struct NodeHealth {
  static constexpr std::uint16_t kId = ids::kNodeHealth;
  std::uint8_t missions_stored = 0;
  std::uint8_t missions_refused = 0;
  std::uint8_t transfers_dropped = 0;
  std::uint8_t frames_ignored = 0;
  std::uint16_t contract_violations = 0;
  template <class Self, class F>
  static constexpr void visit(Self& m, F&& f) {
    f(m.missions_stored);
    f(m.missions_refused);
    f(m.transfers_dropped);
    f(m.frames_ignored);
    f(m.contract_violations);
  }
};

/// The transfer's refused requests since start, each modulo 65536 (the receiver takes
/// differences; fewer than 4,000 requests a second fit on a 500 kbit/s bus).
struct NodeAuth {
  static constexpr std::uint16_t kId = ids::kNodeAuth;
  std::uint16_t requests_forged = 0;
  std::uint16_t requests_stale = 0;
  std::uint16_t requests_unknown_key = 0;
  template <class Self, class F>
  static constexpr void visit(Self& m, F&& f) {
    f(m.requests_forged);
    f(m.requests_stale);
    f(m.requests_unknown_key);
  }
};

struct TlmTracking {
  static constexpr std::uint16_t kId = ids::kTlmTracking;
  float cross_track_m = 0.0f;     ///< [m]
  float vertical_track_m = 0.0f;  ///< [m]
  float speed_error_mps = 0.0f;   ///< [m/s]
  template <class Self, class F>
  static constexpr void visit(Self& m, F&& f) {
    f(m.cross_track_m);
    f(m.vertical_track_m);
    f(m.speed_error_mps);
  }
};

struct TlmAdaptive {
  static constexpr std::uint16_t kId = ids::kTlmAdaptive;
  float speed_weight_norm = 0.0f;
  float diving_w1_norm = 0.0f;
  float diving_w2_norm = 0.0f;
  template <class Self, class F>
  static constexpr void visit(Self& m, F&& f) {
    f(m.speed_weight_norm);
    f(m.diving_w1_norm);
    f(m.diving_w2_norm);
  }
};

struct TlmSteering {
  static constexpr std::uint16_t kId = ids::kTlmSteering;
  float b_hat = 0.0f;  ///< [1/s^2] rudder effectiveness estimate
  float steering_weight_norm = 0.0f;
  template <class Self, class F>
  static constexpr void visit(Self& m, F&& f) {
    f(m.b_hat);
    f(m.steering_weight_norm);
  }
};

struct TlmGuidance {
  static constexpr std::uint16_t kId = ids::kTlmGuidance;
  float progress_m = 0.0f;       ///< [m] horizontal arc length along the path
  float depth_desired_m = 0.0f;  ///< [m] z_d, down positive
  bool complete = false;
  template <class Self, class F>
  static constexpr void visit(Self& m, F&& f) {
    f(m.complete);
    f(m.progress_m);
    f(m.depth_desired_m);
  }
};

struct TlmHeading {
  static constexpr std::uint16_t kId = ids::kTlmHeading;
  float course_desired_rad = 0.0f;   ///< [rad] chi_d
  float heading_desired_rad = 0.0f;  ///< [rad] psi_d
  float heading_ref_rad = 0.0f;      ///< [rad] psi_ref
  template <class Self, class F>
  static constexpr void visit(Self& m, F&& f) {
    f(m.course_desired_rad);
    f(m.heading_desired_rad);
    f(m.heading_ref_rad);
  }
};

struct TlmControl {
  static constexpr std::uint16_t kId = ids::kTlmControl;
  float thrust_n = 0.0f;           ///< [N]
  float pitch_command_rad = 0.0f;  ///< [rad]
  float surge_ref_mps = 0.0f;      ///< [m/s]
  bool port_saturated = false;
  bool starboard_saturated = false;
  bool rudder_saturated = false;
  bool stern_plane_saturated = false;
  template <class Self, class F>
  static constexpr void visit(Self& m, F&& f) {
    f(m.port_saturated);
    f(m.starboard_saturated);
    f(m.rudder_saturated);
    f(m.stern_plane_saturated);
    f(m.thrust_n);
    f(m.pitch_command_rad);
    f(m.surge_ref_mps);
  }
};

// ---- seals (seal.hpp) ------------------------------------------------------------------

/// The seal of a group: bits 4..15 of its freshness value, which members it holds (bit i:
/// the i-th member in ascending id) and their tag. Senders build it with TxSequencer::seal().
template <std::uint16_t Id>
struct Seal {
  static constexpr std::uint16_t kId = Id;
  std::uint16_t freshness = 0;
  std::uint16_t members = 1;
  std::uint32_t tag = 0;
  template <class Self, class F>
  static constexpr void visit(Self& m, F&& f) {
    f(m.freshness);
    f(m.members);
    f(m.tag);
  }
};

using CmdSeal = Seal<ids::kCmdSeal>;
using NavSeal = Seal<ids::kNavSeal>;
using NodeSeal = Seal<ids::kNodeSeal>;

}  // namespace auv::protocol
