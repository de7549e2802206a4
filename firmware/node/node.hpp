// The firmware node: modes, commands, the navigation watchdog and the 10 Hz tick, between
// the CAN bus and the autopilot. It only moves data (PX4 style: the laws are in core/); a
// tick source (tick_source.hpp) decides when handle() and tick() run.
//
// Modes (NODE_STATUS.mode):
//   BOOT      until boot() has applied a configuration; commands are refused
//   IDLE      neutral outputs (propellers stopped, fins centred); path and parameters may
//             change; RUN starts the path from its beginning (autopilot reset)
//   RUN       the autopilot steps on each complete, valid navigation reading; a tick with
//             an incomplete reading holds the last command. A mission may be uploaded (it
//             is stored, not flown); CMD_PATH switches the flown path, at once or at the
//             end of the active segment, the laws' adaptive state going on
//   FAILSAFE  entered from RUN when navigation is lost (none for 0.3 s, or invalid):
//             propellers stop, rudder centred, stern plane to rise (core::failsafe_command).
//             Left for RUN only by a RUN command after a fresh reading; the autopilot then
//             resumes where it stopped (path progress and adaptive state kept, see
//             docs/node.md), its output slewing out of the failsafe command
//   ABORT     operator's stop: the failsafe outputs until IDLE is commanded
//
// The node acts on a frame only when the seal of its group has vouched for it (CMD_SEAL for
// commands, NAV_SEAL for navigation and SYNC; protocol/rx_checker.hpp), so a stranger on
// the bus can neither fly the vehicle nor stop its tick. Commands are answered at once with
// CMD_ACK and NODE_SEAL. Each tick sends, in this order: ACT_COMMAND, TLM_TRACKING,
// TLM_ADAPTIVE, TLM_STEERING, TLM_GUIDANCE, TLM_HEADING, TLM_CONTROL, every tenth tick
// NODE_RX_ERRORS, NODE_RX_CONTENT, NODE_RX_SEQUENCE and NODE_HEALTH, in ABORT NODE_ABORT (the
// reason and the ascent), then NODE_STATUS and NODE_SEAL last (the bench reads the sealed
// NODE_STATUS as "tick done"). In BOOT only NODE_STATUS and NODE_SEAL go out.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "firmware/core/autopilot/ascent.hpp"
#include "firmware/core/autopilot/autopilot.hpp"
#include "firmware/core/autopilot/command_shaper.hpp"
#include "firmware/core/variant.hpp"
#include "firmware/node/can_actuator_output.hpp"
#include "firmware/node/can_navigation_input.hpp"
#include "firmware/node/cycle_stats.hpp"
#include "firmware/node/frame_sender.hpp"
#include "firmware/node/hal_conversions.hpp"
#include "firmware/node/mission_link.hpp"
#include "firmware/node/mission_monitor.hpp"
#include "firmware/node/mission_window.hpp"
#include "firmware/node/nav_watchdog.hpp"
#include "firmware/node/node_parameters.hpp"
#include "firmware/node/path_store.hpp"
#include "firmware/protocol/enums.hpp"
#include "firmware/protocol/messages.hpp"
#include "firmware/protocol/rx_checker.hpp"
#include "hal/can_bus.hpp"
#include "hal/clock.hpp"
#include "hal/freshness_store.hpp"

namespace auv::node::inline AUV_CORE_VARIANT {

/// What the node listens to: commands and CMD_SEAL 0x040..0x043, CMD_FRESHNESS 0x044, SYNC,
/// the NAV block and NAV_SEAL 0x110..0x117, NAV_FRESHNESS 0x118, and the mission transfer's
/// two ids 0x600 and 0x608: only ids of the table.
inline constexpr std::array<hal::CanFilter, 6> kNodeFilters{{
    {0x040, 0x7FC},
    {0x044, 0x7FF},
    {0x080, 0x7FF},
    {0x110, 0x7F8},
    {0x118, 0x7FF},
    {0x600, 0x7F7},
}};

/// When a tick happens, in the three time bases the node uses.
struct TickTime {
  hal::Micros node_time_us = 0;  ///< watchdog time: SYNC tick * period, or the tick deadline
  std::uint32_t index = 0;       ///< tick number (SYNC's, or the node's own count)
  hal::Micros started_us = 0;    ///< clock time the tick began (cycle time starts here)
};

/// What one received frame did. A seal releases its group: the kind is then that of the
/// group (kSync if it held a SYNC, else kCommand or kNavigation).
enum class FrameKind : std::uint8_t {
  kRejected,    ///< the receive checker refused it (counted)
  kHeld,        ///< a frame waiting for its group's seal: not acted on yet
  kNavigation,  ///< NAV parts, kept for the next tick
  kCommand,     ///< CMD_MODE / CMD_PATH / CMD_PARAM, executed and answered
  kSync,        ///< SYNC (after its group's NAV parts): in lockstep, run the tick now
  kIgnored,     ///< good frames that are not for the node
  kMission,     ///< a frame of the mission transfer (mission_link.hpp)
};

struct Handled {
  FrameKind kind = FrameKind::kRejected;
  std::uint32_t sync_tick = 0;  ///< when kind == kSync
};

/// The node, in either build of the core (variant.hpp): node::fl::Node on core::fl::Autopilot
/// (the vehicle build), node::fx::Node on core::fx::Autopilot (the fixed-point build, for a
/// vehicle computer without an FPU; auv_node_fx). One source, node.cpp.
class Node {
 public:
  static constexpr hal::Micros kPeriod_us = 100'000;
  static constexpr hal::Micros kNavTimeout_us = 300'000;
  static constexpr std::uint32_t kRxErrorsEveryTicks = 10;  ///< NODE_RX_* at 1 Hz

  /// The clock only measures cycle times. `keys` authenticates the bus (docs/security.md)
  /// and takes a rotated key (the seals of checker and sender follow it); `freshness` keeps
  /// the streams' freshness across a reboot. Contract: all outlive the node.
  Node(hal::CanBus& bus, hal::Clock& clock, protocol::KeyRing& keys,
       hal::FreshnessStore& freshness);
  Node(const Node&) = delete;
  Node& operator=(const Node&) = delete;

  /// BOOT -> IDLE with this configuration; on failure the node stays in BOOT.
  BootResult boot(const NodeConfig& config);

  /// One received frame: checked and held; a seal that matches releases its group: kept
  /// (navigation), executed and answered (commands) or reported (SYNC). Never fails: a bad
  /// frame is a counter.
  Handled handle(const protocol::CanFrame& frame);

  /// One tick: watchdog, mode, autopilot, outputs, telemetry, status.
  void tick(const TickTime& time);

  /// Ticks that missed their deadline, as the tick source saw them.
  void add_overruns(std::uint32_t missed) { stats_.add_overruns(missed); }

  /// Sends frames the bus could not take earlier.
  void flush() { sender_.flush(); }
  [[nodiscard]] bool has_backlog() const { return sender_.has_backlog(); }

  /// The mission transfer (mission_link.hpp): its stored mission and counters.
  [[nodiscard]] const MissionLink& mission_link() const { return mission_link_; }
  /// The id of the bus key in use (0: the provisioned one; one more per rotation).
  [[nodiscard]] std::uint8_t key_id() const { return keys_.id(); }

  [[nodiscard]] protocol::NodeMode mode() const { return mode_; }
  [[nodiscard]] const NodeParameters& parameters() const { return params_; }
  [[nodiscard]] std::uint8_t path() const { return path_id_; }
  [[nodiscard]] const CycleStats& cycle_stats() const { return stats_; }
  [[nodiscard]] const protocol::RxCounters& rx_counters() const { return checker_.counters(); }
  /// Frames waiting for their seal (every frame handled is accepted, rejected or held).
  [[nodiscard]] std::size_t rx_held() const { return checker_.held(); }
  [[nodiscard]] const core::Autopilot& autopilot() const { return autopilot_; }
  /// The last step's telemetry in the mission's terms (TLM_*): its progress, completion and
  /// segment, not the core's within its window.
  [[nodiscard]] const core::AutopilotTelemetry& telemetry() const {
    return autopilot_out_.telemetry;
  }
  /// Segments of the path flown (the mission's, or the built-in path's); 0 without one.
  [[nodiscard]] std::size_t flown_segments() const { return windows_[flown_].source_size(); }
  [[nodiscard]] const core::ActuatorCommand& last_command() const { return command_; }
  [[nodiscard]] std::uint8_t last_fault_bits() const { return fault_bits_; }
  [[nodiscard]] const NavStatus& nav_status() const { return watchdog_.status(); }
  [[nodiscard]] std::uint32_t frames_dropped() const { return sender_.dropped(); }
  /// Why the node is in ABORT (kNone in every other mode).
  [[nodiscard]] AbortReason abort_reason() const { return abort_reason_; }
  /// In ABORT: the ascent has come within its surface depth (propellers off).
  [[nodiscard]] bool at_surface() const { return ascent_.at_surface(); }

 private:
  /// One frame a seal released.
  Handled dispatch(const protocol::CommittedFrame& committed);
  void on_mode(const protocol::CmdMode& m, std::uint8_t counter);
  void on_path(const protocol::CmdPath& m, std::uint8_t counter);
  void on_param(const protocol::CmdParam& m, std::uint8_t counter);
  void ack(protocol::AckResult result, protocol::CommandKind kind, std::uint8_t counter,
           std::uint8_t argument, float value);
  /// Applies parameters (and re-selects the path); on refusal nothing changes.
  [[nodiscard]] bool apply_configuration(const NodeParameters& p);
  /// A mission the link stored becomes the upload slot's path (and stays selected if it was,
  /// in IDLE; in RUN the flown path changes only on CMD_PATH).
  void take_mission();
  /// Path 255 selected again from the store (IDLE: the stored mission is the selected one).
  void reselect_uploaded();
  /// With the uploaded mission selected: its speed as parameter 2.
  void fly_mission_speed();
  /// CMD_PATH in RUN: the path in place of the flown one, now or at the segment's end.
  [[nodiscard]] protocol::AckResult switch_in_flight(const protocol::CmdPath& m);
  /// The switch itself to the pending window; false (nothing changed) when the autopilot
  /// refuses the path.
  bool switch_path(std::uint8_t path_id);
  /// Builds `window` for path `id` at the navigation's origin. false: unknown id, or no
  /// window of it fits around the origin (the vehicle too far from the mission's start).
  [[nodiscard]] bool load(MissionWindow& window, std::uint8_t id);
  /// Selects path id for the next run (boot, IDLE): its window and the autopilot's path.
  /// false: nothing changed (unknown id, or a path the autopilot refuses).
  [[nodiscard]] bool select_path(std::uint8_t id);
  /// The pending window (path id, taken by the autopilot) becomes the flown one.
  void fly_pending(std::uint8_t id);
  /// The navigation's origin moved: the windows and the autopilot's path with it.
  void follow_origin(const hal::NavReading& reading);
  /// After a step: the telemetry in the mission's terms (progress, completion, segment),
  /// and the window moved on where it can.
  void step_window(core::AutopilotTelemetry& t);
  [[nodiscard]] MissionWindow& flown_window() { return windows_[flown_]; }
  [[nodiscard]] MissionWindow& pending_window() { return windows_[1 - flown_]; }
  [[nodiscard]] core::ActuatorCommand run_tick(const hal::NavReading& reading, NavHealth health,
                                               hal::Micros node_time_us);
  /// The monitors on this tick; a trip moves the node to ABORT.
  void supervise(const hal::NavReading& reading, const NavStatus& nav, hal::Micros node_time_us);
  void enter_abort(AbortReason reason);
  /// ABORT's command: the ascent, controlled with a fresh reading, else open loop.
  [[nodiscard]] core::ActuatorCommand abort_tick(const hal::NavReading& reading,
                                                 const NavStatus& nav);
  [[nodiscard]] core::ActuatorCommand ascent_command(const hal::NavReading& reading,
                                                     const NavStatus& nav);
  [[nodiscard]] std::uint8_t fault_bits(const NavStatus& nav) const;
  void send_outputs(const TickTime& time, const NavStatus& nav);
  /// Seals the open NODE group, with a request for a peer stream this node is behind on;
  /// alone: a group of the request alone when nothing else is open.
  void seal_outputs(bool alone = false);
  /// A *_FRESHNESS frame a seal released: a request for the NODE stream is taken.
  template <class M>
  void take_request(const M& m);

  hal::CanBus& bus_;
  hal::Clock& clock_;
  protocol::RxChecker checker_;
  FrameSender sender_;
  CanNavigationInput navigation_{};
  CanActuatorOutput actuators_;
  NavWatchdog watchdog_{kNavTimeout_us};
  core::Autopilot autopilot_{};
  core::CommandShaper output_stage_{};  ///< slews RUN outputs from whatever was sent before
  core::Real period_s_ = core::R(0.1);  ///< the configuration's control period
  PathStore paths_{};
  /// The flown path's window, and a path being selected or switched to (mission_window.hpp).
  std::array<MissionWindow, 2> windows_{};
  std::size_t flown_ = 0;
  GridOrigin origin_{};  ///< the navigation's, from the last complete reading
  protocol::KeyRing& keys_;
  MissionLink mission_link_;
  NodeParameters params_{};
  std::uint8_t path_id_ = path_id::kNone;
  /// kPending: a CMD_PATH SEGMENT_END waits for its segment's end; kDue: it came, the next
  /// step flies the new path.
  enum class PathSwitchState : std::uint8_t { kNone, kPending, kDue };
  PathSwitchState switch_ = PathSwitchState::kNone;
  std::uint8_t switch_path_id_ = 0;       ///< ... to this path
  std::uint8_t switch_from_segment_ = 0;  ///< ... leaving this segment of the mission
  /// In RUN a mission was stored in slot 255 while the slot's earlier one is flown: the
  /// flown path 255 is no longer what a CMD_PATH 255 would fly.
  bool slot_restored_ = false;
  protocol::NodeMode mode_ = protocol::NodeMode::Boot;
  core::AutopilotOutput autopilot_out_{};  ///< the last step's output (telemetry source)
  MissionProgress progress_{};             ///< the last step's along the whole mission
  core::ActuatorCommand command_{};        ///< what went to the actuators last
  bool limited_ = false;                   ///< this tick's command was limited somewhere
  CycleStats stats_{};
  MissionMonitor monitor_{};
  core::Ascent ascent_{};
  AbortReason abort_reason_ = AbortReason::None;
  protocol::AscentPhase ascent_phase_ = protocol::AscentPhase::Controlled;
  bool run_clock_started_ = false;  ///< the first RUN tick after IDLE sets run_started_us_
  hal::Micros run_started_us_ = 0;
  bool in_failsafe_ = false;  ///< failsafe_since_us_ is the start of this failsafe
  hal::Micros failsafe_since_us_ = 0;
  // Counters at the last NODE_STATUS, for the "since the last status" fault bits.
  std::uint32_t rejected_at_status_ = 0;
  std::uint32_t overruns_at_status_ = 0;
  std::uint32_t dropped_at_status_ = 0;
  std::uint8_t fault_bits_ = 0;
  /// Stale seals seen; the first and every kAnswerEveryStaleSeal-th is answered with a
  /// request (a stranger's replays get one frame pair for eight).
  static constexpr std::uint32_t kAnswerEveryStaleSeal = 8;
  std::uint32_t stale_seals_ = 0;
};

}  // namespace auv::node::inline AUV_CORE_VARIANT
