// Flies a scenario: the plant plays the vehicle, a sensor model turns its state into
// navigation, and the firmware node flies it over CAN at 10 Hz: plant -> NAV frames ->
// bus -> node (decode, autopilot, encode) -> ACT_COMMAND -> plant. The bus is the in-process
// loopback (the default: the node runs in this process) or a SocketCAN interface with
// auv-fw on it; both exchange the same frames, so both give the same log.
#pragma once

#include <functional>
#include <limits>
#include <string>

#include "firmware/core/autopilot/autopilot.hpp"
#include "firmware/crypto/cmac.hpp"
#include "firmware/node/node.hpp"
#include "firmware/node/node_parameters.hpp"
#include "hal/freshness_store.hpp"
#include "host_sim/mission/can_bridge.hpp"
#include "host_sim/mission/in_process_firmware.hpp"
#include "host_sim/mission/mission_upload.hpp"
#include "host_sim/mission/scenario.hpp"
#include "host_sim/mission/truth_track.hpp"
#include "host_sim/plant/plant.hpp"

namespace auv::sim {

enum class TickSource {
  kSync,      ///< lockstep: SYNC per tick, wait for the node's answer (deterministic)
  kRealtime,  ///< wall clock: NAV every 100 ms, the latest ACT_COMMAND applied (needs auv-fw)
};

struct MissionOptions {
  core::ControllerKind controller = core::ControllerKind::kAdaptive;
  core::GainPreset gains = core::GainPreset::kTuned;
  double step_s = 0.01;          ///< plant RK4 step
  std::string bus = "loopback";  ///< "loopback" or a SocketCAN interface (vcan0, can0)
  TickSource tick = TickSource::kSync;
  CoreKind core = CoreKind::kFloat;
  double nav_cut_at_s = -1.0;  ///< from this time no NAV frames go out (< 0: never) ...
  double nav_cut_for_s = 1.0;  ///< ... for this long
  /// The operator's reaction: RUN this long after navigation is back and the node reports
  /// FAILSAFE with fresh navigation (so the latch is visible on the bus first).
  double resume_after_s = 1.0;
  double startup_timeout_s = 10.0;  ///< over SocketCAN: how long auv-fw may take to answer
  /// Over SocketCAN: the bus key file and this side's freshness file (docs/security.md); in
  /// this process a key is made for the run and the freshness kept in RAM.
  std::string key_path;
  std::string freshness_path;
  double reply_timeout_s = 5.0;  ///< lockstep over SocketCAN: longest wait for one tick
  /// Stop the run as diverged when the truth is farther than this off the path (<= 0: never).
  double divergence_m = 0.0;
  /// The paper's own conditions (paper_conditions.hpp): the float core alone, no node, no
  /// bus, stepped every paper_period_s, with ideal actuators.
  bool paper_conditions = false;
  double paper_period_s = 0.01;  ///< its control period: a whole number of plant steps
  /// Its fins' range [rad], in the plant and in the autopilot; infinite: no limit.
  double paper_fin_limit_rad = std::numeric_limits<double>::infinity();
};

/// Everything known at one tick, for the log and the metrics.
struct MissionTick {
  double time_s = 0.0;
  PlantState truth;                 ///< at time_s, before the command is applied
  double surge_rel_mps = 0;         ///< u relative to the water
  Vec3 current_ned = Vec3::Zero();  ///< at the vehicle's depth
  TrackError track;                 ///< the truth: the plant against the scenario's path
  core::NavSample nav;              ///< as the node received it (errors, wire-quantised)
  node::GridOrigin nav_origin;      ///< nav's north and east are from this grid point
  core::AutopilotOutput autopilot;  ///< decoded from ACT_COMMAND and the TLM frames
  bool surfaced = false;
  bool nav_sent = true;  ///< false inside a navigation cut or when the INS dropped the tick
  NodeReport node;       ///< NODE_STATUS of this tick (mode, faults, cycle times)
};

/// The node's receive counts as its telemetry reports them (NODE_RX_*, 16-bit counts once a
/// second; a 500 kbit/s bus carries fewer than 11,000 frames a second, so differences modulo
/// 65,536 between two reports are exact): totals since the node started, as the simulator
/// rebuilt them. They lag the node's own counters by at most a second.
struct NodeRxTotals {
  int reports = 0;
  std::uint64_t unknown_id = 0, wrong_dlc = 0, bad_crc = 0;
  std::uint64_t out_of_range = 0, unsealed = 0, bad_seal = 0;
  std::uint64_t repeated_counter = 0, skipped_counter = 0, accepted = 0;
  /// The mission transfer's refused requests (NODE_AUTH, the same way).
  std::uint64_t requests_forged = 0, requests_stale = 0, requests_unknown_key = 0;
  /// Adds what the report says came since the previous one.
  void add(const protocol::RxReport& report);
  void add(const protocol::NodeAuth& report);

 private:
  protocol::RxReport last_{};
  protocol::NodeAuth last_auth_{};
};

struct MissionResult {
  bool configured = false;
  std::string error;  ///< set when the run could not start or broke off
  /// The end of the path was reached: the node said so, and the truth agrees (the vehicle is
  /// within kCompletionToleranceM of the path's end along it).
  bool completed = false;
  bool node_completed = false;    ///< the node said so (its belief, from its navigation)
  double path_length_m = 0.0;     ///< horizontal length of the scenario's path
  double final_progress_m = 0.0;  ///< the truth's progress along it at the last tick
  bool diverged = false;   ///< stopped: farther than MissionOptions::divergence_m off the path
  bool nonfinite = false;  ///< stopped: the plant's state became NaN or infinite
  bool surfaced = false;
  double first_surfaced_time_s = 0.0;
  // Supervision: the node went to ABORT (NODE_ABORT says why) and flew its ascent.
  bool aborted = false;
  protocol::AbortReason abort_reason = protocol::AbortReason::None;
  double aborted_at_s = -1.0;  ///< first tick the node reported ABORT
  /// The truth came within kSurfaceDepthM of the surface during the abort: the run stops
  /// there, since the model has no free surface (< 0: it did not, by the end of the run).
  double reached_surface_at_s = -1.0;
  double end_time_s = 0.0;
  int ticks = 0;
  // Navigation cut and failsafe (times < 0: did not happen).
  double last_nav_before_failsafe_s = -1.0;  ///< last tick with NAV frames before it
  double failsafe_at_s = -1.0;               ///< first tick the node reported FAILSAFE
  double resumed_at_s = -1.0;                ///< first tick in RUN again after it
  double run_command_at_s = -1.0;            ///< first tick the operator's RUN went with
  int failsafe_entries = 0;
  NodeRxTotals node_rx;  ///< from the node's telemetry
};

/// How far short of the path's end (along it) a run the node calls complete may end and
/// still count as completed: a DVL-aided INS's position error after a long mission.
inline constexpr double kCompletionToleranceM = 5.0;

/// An abort's ascent has reached the surface when the truth is this shallow (docs/node.md).
inline constexpr double kSurfaceDepthM = 0.5;

/// The DBC label of an abort reason, lower case ("cross_track", "navigation_lost", ...).
[[nodiscard]] const char* abort_reason_name(protocol::AbortReason reason);

/// The autopilot's choices a scenario and options give: the node's parameters 0-5, 7, 8 and
/// the fixed-point core's setup, one type (core/autopilot/autopilot_setup.hpp).
core::AutopilotSetup autopilot_setup_for(const Scenario& scenario, const MissionOptions& options);

/// The node's parameters a scenario and options give.
node::NodeParameters node_parameters_for(const Scenario& scenario, const MissionOptions& options);

/// The autopilot configuration a scenario and options give (the node builds the same).
core::AutopilotConfig autopilot_config_for(const Scenario& scenario, const MissionOptions& options);

/// Runs until the path is complete or the scenario's duration; `on_tick` sees every tick.
/// The bus is options.bus: "loopback" (a node in this process) or a SocketCAN interface.
MissionResult run_mission(const Scenario& scenario, const MissionOptions& options,
                          const std::function<void(const MissionTick&)>& on_tick);

/// The same over a bus the caller holds: node_in_process when the node behind it runs in
/// this process (it answers at once: the upload's waits take no time), false for a real
/// bus. A bus and its node may fly several missions one after the other, with the same
/// credentials (the freshness goes on); each flies as on a fresh node.
MissionResult run_mission_on(hal::CanBus& bus, bool node_in_process, BusCredentials credentials,
                             const Scenario& scenario, const MissionOptions& options,
                             const std::function<void(const MissionTick&)>& on_tick);

}  // namespace auv::sim
