// The mission loop: plant, sensor model, CAN bridge, the node on the other side.
#include "host_sim/mission/mission_runner.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "firmware/core/math.hpp"
#include "firmware/node/path_store.hpp"
#include "hal/linux/linux_clock.hpp"
#include "hal/linux/socketcan_bus.hpp"
#include "hal/loopback/manual_clock.hpp"
#include "hal/loopback/ram_freshness_store.hpp"
#include "host_sim/mission/credential_files.hpp"
#include "host_sim/mission/in_process_firmware.hpp"
#include "host_sim/mission/mission_upload.hpp"
#include "host_sim/mission/open_can_interface.hpp"
#include "host_sim/mission/paper_conditions.hpp"
#include "host_sim/mission/simulated_world.hpp"

namespace auv::sim {
namespace {

namespace p = protocol;

constexpr double kPeriodS = 0.1;
constexpr hal::Micros kPeriodUs = 100'000;

const char* ack_name(p::AckResult r) {
  switch (r) {
    case p::AckResult::Accepted:
      return "accepted";
    case p::AckResult::RejectedInMode:
      return "rejected in this mode";
    case p::AckResult::UnknownId:
      return "unknown id";
    case p::AckResult::ValueOutOfRange:
      return "value out of range";
  }
  return "?";
}

/// Sends one command and says what went wrong, or "".
template <class M>
std::string expect_accepted(CanBridge& bridge, const M& m, int attempts, hal::Micros timeout_us,
                            const std::string& what) {
  const CommandOutcome c = bridge.command(m, attempts, timeout_us);
  if (!c.answered) {
    return "the firmware did not answer " + what;
  }
  if (c.result != p::AckResult::Accepted) {
    return "the firmware refused " + what + ": " + ack_name(c.result);
  }
  return "";
}

}  // namespace

core::AutopilotSetup autopilot_setup_for(const Scenario& scenario, const MissionOptions& options) {
  core::AutopilotSetup s;
  s.controller = options.controller;
  s.gains = options.gains;
  s.surge_ref_mps = static_cast<float>(scenario.surge_ref_mps);
  s.lookahead_factor = static_cast<float>(scenario.lookahead_factor);
  s.guidance_law = scenario.guidance_law;
  s.stock_propellers = scenario.propeller == "stock";
  s.corner_radius_m = static_cast<float>(scenario.corner_radius_m);
  s.turn_preview_s = static_cast<float>(scenario.turn_preview_s);
  return s;
}

node::NodeParameters node_parameters_for(const Scenario& scenario, const MissionOptions& options) {
  node::NodeParameters n;
  n.autopilot = autopilot_setup_for(scenario, options);
  n.monitors = scenario.supervision;  // sent as parameters 9-22, over any bus
  return n;
}

core::AutopilotConfig autopilot_config_for(const Scenario& scenario,
                                           const MissionOptions& options) {
  return core::make_autopilot_config(autopilot_setup_for(scenario, options));
}

namespace {

/// The deepest depth a scenario's mission declares: the vehicle's (the node's check).
constexpr double kMissionDepthLimitM = 100.0;

/// Attempts and timeouts matter over SocketCAN only (in-process answers are immediate).
constexpr hal::Micros kCommandTimeoutUs = 200'000;

/// The session before the first tick; returns what went wrong, or "".
///   1. CMD_MODE IDLE, repeated until auv-fw answers (it may start after us);
///   2. lockstep: one tick in IDLE (NAV + SYNC 0). It also lines up the node's counter
///      checks with this run's streams: a long-running auv-fw rejects the first frame of
///      each restarted stream, here, so a second run flies exactly like the first;
///   3. a path that is not built in: uploaded (ISO-TP, docs/protocol.md "Missions");
///   4. every parameter, the path, CMD_MODE RUN.
std::string start_session(CanBridge& bridge, hal::Clock& clock, bool real_bus,
                          const Scenario& scenario, const MissionOptions& options,
                          std::uint8_t path_id, const core::NavSample& start_nav,
                          node::GridOrigin start_origin,
                          const protocol::mission::WireMission* mission, hal::Clock& upload_clock,
                          BusCredentials credentials) {
  const bool lockstep = options.tick == TickSource::kSync;
  const int first_attempts =
      std::max(1, static_cast<int>(std::lround(options.startup_timeout_s / 0.2)));
  std::string problem =
      expect_accepted(bridge, p::CmdMode{p::ModeRequest::Idle}, first_attempts, kCommandTimeoutUs,
                      "the IDLE command (is auv-fw running on " + options.bus + "?)");
  if (!problem.empty()) {
    return problem;
  }
  if (lockstep) {
    NodeReply reply;
    if (real_bus) {
      bridge.collect_until(reply, clock.now_us() + 250'000);  // a node on its own clock talks
      if (reply.status_received) {
        return "auv-fw ticks on its own clock (--tick realtime) but this run is lockstep: start "
               "it with --tick sync, or run this with --tick realtime";
      }
    }
    for (int attempt = 0; attempt < 3 && !reply.status_received; ++attempt) {
      (void)bridge.send_navigation(start_nav, start_origin);
      bridge.send_sync(0);
      (void)bridge.await_tick(reply, kCommandTimeoutUs * 5);
    }
    if (!reply.status_received) {
      return "the firmware did not answer SYNC (is auv-fw running with --tick sync?)";
    }
  }
  if (mission != nullptr) {
    const UploadResult up = upload_mission(bridge.bus(), upload_clock, credentials, *mission, 3,
                                           real_bus ? 2'000'000 : 1'000'000);
    if (!bridge.listen()) {
      return "the bus refused the simulator's receive filters";
    }
    if (!up.error.empty()) {
      return up.error + " (is auv-fw older than the mission transfer?)";
    }
    if (up.ack.result != protocol::mission::MissionResult::kOk) {
      std::string where;
      if (up.ack.index != protocol::mission::kNoIndex) {
        where = " at segment " + std::to_string(up.ack.index);
      }
      return "the node refused the scenario's path: " +
             std::string(protocol::mission::to_string(up.ack.result)) + where;
    }
    if (up.ack.crc != protocol::mission::crc_of(*mission)) {
      return "the node stored another mission than was sent (CRC of its answer differs)";
    }
  }
  const node::NodeParameters parameters = node_parameters_for(scenario, options);
  for (std::uint8_t id = 0; id < node::param::kCount; ++id) {
    problem = expect_accepted(bridge, p::CmdParam{id, node::parameter_value(parameters, id)}, 5,
                              kCommandTimeoutUs, "parameter " + std::to_string(id));
    if (!problem.empty()) {
      return problem;
    }
  }
  problem = expect_accepted(bridge, p::CmdPath{path_id}, 5, kCommandTimeoutUs,
                            "path " + std::to_string(path_id));
  if (!problem.empty()) {
    return problem;
  }
  return expect_accepted(bridge, p::CmdMode{p::ModeRequest::Run}, 5, kCommandTimeoutUs,
                         "the RUN command");
}

/// Failsafe bookkeeping and the operator's RUN after a navigation cut.
class Operator {
 public:
  explicit Operator(const MissionOptions& o)
      : cut_from_s_(o.nav_cut_at_s),
        cut_to_s_(o.nav_cut_at_s + o.nav_cut_for_s),
        resume_after_s_(o.resume_after_s) {}

  /// Inside the cut no NAV frames go out. k * 0.1 is not exact: a hundredth of a tick.
  [[nodiscard]] bool sends_navigation(double t_s) const {
    return !(cut_from_s_ >= 0.0 && t_s > cut_from_s_ - 1e-3 && t_s < cut_to_s_ - 1e-3);
  }

  /// Before a tick's frames: RUN, once the node waits in failsafe with fresh navigation.
  void before_tick(double t_s, CanBridge& bridge, MissionResult& result) {
    if (resume_ && t_s >= cut_to_s_ + resume_after_s_ - 1e-3) {
      (void)bridge.command(p::CmdMode{p::ModeRequest::Run}, 5, kCommandTimeoutUs);
      if (result.run_command_at_s < 0.0) {
        result.run_command_at_s = t_s;
      }
      resume_ = false;
    }
  }

  /// After the node's answer.
  void after_tick(double t_s, bool nav_sent, const NodeReport& node, MissionResult& result) {
    if (nav_sent) {
      last_nav_s_ = t_s;
    }
    if (node.mode == p::NodeMode::Failsafe && previous_ != p::NodeMode::Failsafe) {
      ++result.failsafe_entries;
      if (result.failsafe_at_s < 0.0) {
        result.failsafe_at_s = t_s;
        result.last_nav_before_failsafe_s = last_nav_s_;
      }
    }
    if (node.mode == p::NodeMode::Run && previous_ == p::NodeMode::Failsafe &&
        result.resumed_at_s < 0.0) {
      result.resumed_at_s = t_s;
    }
    constexpr std::uint8_t kNavFaults = p::fault::kNavStale | p::fault::kNavInvalid;
    resume_ = node.mode == p::NodeMode::Failsafe && (node.fault_bits & kNavFaults) == 0;
    previous_ = node.mode;
  }

 private:
  double cut_from_s_;
  double cut_to_s_;
  double resume_after_s_;
  double last_nav_s_ = -1.0;
  bool resume_ = false;
  p::NodeMode previous_ = p::NodeMode::Run;
};

}  // namespace

const char* abort_reason_name(p::AbortReason reason) {
  switch (reason) {
    case p::AbortReason::None:
      return "none";
    case p::AbortReason::Operator:
      return "operator";
    case p::AbortReason::CrossTrack:
      return "cross_track";
    case p::AbortReason::NoProgress:
      return "no_progress";
    case p::AbortReason::Depth:
      return "depth";
    case p::AbortReason::OperatingBox:
      return "operating_box";
    case p::AbortReason::Attitude:
      return "attitude";
    case p::AbortReason::MissionTime:
      return "mission_time";
    case p::AbortReason::MissionWindow:
      return "mission_window";
    case p::AbortReason::NavigationLost:
      return "navigation_lost";
  }
  return "unknown";
}

void NodeRxTotals::add(const protocol::RxReport& report) {
  const auto delta = [](std::uint16_t now, std::uint16_t before) {
    return static_cast<std::uint64_t>(static_cast<std::uint16_t>(now - before));
  };
  unknown_id += delta(report.errors.unknown_id, last_.errors.unknown_id);
  wrong_dlc += delta(report.errors.wrong_dlc, last_.errors.wrong_dlc);
  bad_crc += delta(report.errors.bad_crc, last_.errors.bad_crc);
  out_of_range += delta(report.content.out_of_range, last_.content.out_of_range);
  unsealed += delta(report.content.unsealed, last_.content.unsealed);
  bad_seal += delta(report.content.bad_seal, last_.content.bad_seal);
  repeated_counter += delta(report.sequence.repeated_counter, last_.sequence.repeated_counter);
  skipped_counter += delta(report.sequence.skipped_counter, last_.sequence.skipped_counter);
  accepted += delta(report.sequence.accepted, last_.sequence.accepted);
  last_ = report;
  ++reports;
}

void NodeRxTotals::add(const protocol::NodeAuth& report) {
  const auto delta = [](std::uint16_t now, std::uint16_t before) {
    return static_cast<std::uint64_t>(static_cast<std::uint16_t>(now - before));
  };
  requests_forged += delta(report.requests_forged, last_auth_.requests_forged);
  requests_stale += delta(report.requests_stale, last_auth_.requests_stale);
  requests_unknown_key += delta(report.requests_unknown_key, last_auth_.requests_unknown_key);
  last_auth_ = report;
}

MissionResult run_mission(const Scenario& scenario, const MissionOptions& options,
                          const std::function<void(const MissionTick&)>& on_tick) {
  if (options.paper_conditions) {
    return run_paper_conditions_mission(scenario, options, on_tick);
  }
  if (options.bus == "loopback") {
    // Booted with the defaults, as auv-fw is: the scenario's configuration, its supervision
    // included (parameters 9-22), reaches the node over the bus either way.
    const crypto::Aes128Key key_bytes = random_bus_key();
    InProcessFirmware firmware(options.core, key_bytes);
    const crypto::CmacKey key(key_bytes);
    hal::RamFreshnessStore freshness;
    return run_mission_on(firmware, true, {key, freshness}, scenario, options, on_tick);
  }
  const CredentialFiles credentials =
      open_credential_files(options.key_path, options.freshness_path);
  if (!credentials.error.empty()) {
    MissionResult refused;
    refused.error = credentials.error;
    return refused;
  }
  hal::SocketCanBus socketcan;
  if (std::string opened = open_can_interface(socketcan, options.bus); !opened.empty()) {
    MissionResult result;
    result.error = std::move(opened);
    return result;
  }
  return run_mission_on(socketcan, false,
                        {*credentials.key, *credentials.freshness, credentials.key_id}, scenario,
                        options, on_tick);
}

MissionResult run_mission_on(hal::CanBus& bus, bool node_in_process, BusCredentials credentials,
                             const Scenario& scenario, const MissionOptions& options,
                             const std::function<void(const MissionTick&)>& on_tick) {
  MissionResult result;
  {
    // The node does the same checks; here they give the run's error messages.
    core::Autopilot check;
    if (check.configure(autopilot_config_for(scenario, options)) != core::AutopilotError::kOk) {
      result.error = "the autopilot refused its configuration";
      return result;
    }
    if (check.set_path(scenario.path) != core::AutopilotError::kOk) {
      result.error = "the autopilot refused the path";
      return result;
    }
  }
  const bool lockstep = options.tick == TickSource::kSync;
  if (!lockstep && node_in_process) {
    result.error = "--tick realtime needs a CAN interface with auv-fw on it (--bus vcan0)";
    return result;
  }
  // A path that is not built in is uploaded as a mission, to a node in this process as to
  // auv-fw on a real bus: both then fly the same wire-rounded path (1 cm, 1 urad).
  std::uint8_t path_id = node::builtin_path_id(scenario.path);
  WireMissionResult mission;
  if (path_id == node::path_id::kNone) {
    mission = wire_mission(scenario.path, scenario.surge_ref_mps, kMissionDepthLimitM, 1);
    if (!mission.error.empty()) {
      result.error = "the scenario's path cannot be a mission: " + mission.error;
      return result;
    }
    path_id = node::path_id::kUploaded;
  }

  hal::LinuxClock clock;
  CanBridge bridge(bus, clock, credentials.key, credentials.freshness);
  if (!bridge.listen()) {
    result.error = "the bus refused the simulator's receive filters";
    return result;
  }

  SimulatedWorld world(scenario, options.step_s);
  result.path_length_m = world.track().length_m();

  WorldSample w = world.sample(0);
  // In this process the node answers at once: the upload's waits (STmin) take no time.
  hal::ManualClock instant_clock(clock.now_us());
  hal::Clock& upload_clock =
      !node_in_process ? static_cast<hal::Clock&>(clock) : static_cast<hal::Clock&>(instant_clock);
  result.error = start_session(
      bridge, clock, !node_in_process, scenario, options, path_id, w.nav, w.nav_origin,
      path_id == node::path_id::kUploaded ? &mission.mission : nullptr, upload_clock, credentials);
  if (!result.error.empty()) {
    return result;
  }
  result.configured = true;

  const int max_ticks = static_cast<int>(std::lround(scenario.duration_s / kPeriodS));
  const hal::Micros reply_timeout_us = static_cast<hal::Micros>(options.reply_timeout_s * 1e6);
  hal::Micros deadline_us = clock.now_us() + kPeriodUs;
  Operator op(options);
  NodeReply reply;
  bool heard = false;  // real time: any NODE_STATUS yet
  for (int k = 0; k <= max_ticks; ++k) {
    if (k > 0) {
      w = world.sample(k);
    }
    MissionTick tick;
    tick.time_s = w.time_s;
    tick.truth = w.truth;
    tick.current_ned = w.current_ned;
    tick.surge_rel_mps = w.surge_rel_mps;
    tick.track = w.track;
    tick.nav_sent = op.sends_navigation(tick.time_s) && w.nav_available;
    op.before_tick(tick.time_s, bridge, result);
    core::NavSample nav_on_wire{};
    if (tick.nav_sent) {
      nav_on_wire = bridge.send_navigation(w.nav, w.nav_origin);
    }
    if (lockstep) {
      bridge.send_sync(static_cast<std::uint32_t>(k + 1));
      if (!bridge.await_tick(reply, reply_timeout_us)) {
        result.error = "no answer from the firmware to SYNC " + std::to_string(k + 1) +
                       " (t = " + std::to_string(tick.time_s) + " s)";
        break;
      }
    } else {
      bridge.collect_until(reply, deadline_us);
      deadline_us += kPeriodUs;
      heard = heard || reply.status_received;
      if (!heard && k == 10) {
        result.error =
            "no NODE_STATUS from the firmware for 1 s: is auv-fw running with --tick "
            "realtime?";
        break;
      }
    }
    // The log's navigation is what the wire carried: the sent frames, or when nothing went
    // out this tick, the sample through the same quantisation.
    tick.nav = tick.nav_sent ? nav_on_wire : CanBridge::as_received(w.nav, w.nav_origin);
    tick.nav_origin = w.nav_origin;
    tick.autopilot = reply.autopilot;
    auto& t = tick.autopilot.telemetry;
    t.heading_error_rad = core::math::wrap_pi(tick.nav.yaw_rad - t.heading_ref_rad);
    tick.node = reply.node;
    if (reply.node.rx_report) {
      result.node_rx.add(reply.node.rx);
      reply.node.rx_report = false;
    }
    if (reply.node.auth_report) {
      result.node_rx.add(reply.node.auth);
      reply.node.auth_report = false;
    }
    tick.surfaced = world.plant().surfaced();
    op.after_tick(tick.time_s, tick.nav_sent, reply.node, result);

    on_tick(tick);
    ++result.ticks;
    result.end_time_s = tick.time_s;
    result.final_progress_m = tick.track.progress_m;
    if (!world.plant().finite()) {
      result.nonfinite = true;
      result.error =
          "the plant state became non-finite at t = " + std::to_string(tick.time_s) + " s";
      break;
    }
    if (diverged(tick.track, options.divergence_m)) {
      result.diverged = true;
      result.error = "diverged: more than " + std::to_string(options.divergence_m) +
                     " m off the path at t = " + std::to_string(tick.time_s) + " s";
      break;
    }
    if (reply.node.mode == p::NodeMode::Abort) {
      if (!result.aborted) {
        result.aborted = true;
        result.abort_reason = reply.node.abort_reason;
        result.aborted_at_s = tick.time_s;
      }
      if (tick.truth.eta(2) < kSurfaceDepthM) {
        result.reached_surface_at_s = tick.time_s;
        break;  // the model has no free surface: the run ends here
      }
    }
    if (t.complete) {
      result.node_completed = true;
      break;
    }
    if (k == max_ticks)
      break;
    world.act(tick.time_s, tick.autopilot.command);
  }
  result.completed = result.node_completed &&
                     result.final_progress_m >= result.path_length_m - kCompletionToleranceM;
  // Leave the node idle (propellers stopped); it does not change the run.
  (void)bridge.command(p::CmdMode{p::ModeRequest::Idle}, 2, kCommandTimeoutUs);
  result.surfaced = world.plant().surfaced();
  result.first_surfaced_time_s = world.plant().first_surfaced_time_s();
  return result;
}

}  // namespace auv::sim
