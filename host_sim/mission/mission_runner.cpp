// The mission loop: plant, sensor model, CAN bridge, the node on the other side.
#include "host_sim/mission/mission_runner.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>

#include "firmware/core/math.hpp"
#include "firmware/node/path_store.hpp"
#include "hal/linux/linux_clock.hpp"
#include "hal/linux/socketcan_bus.hpp"
#include "host_sim/mission/in_process_firmware.hpp"

namespace auv::sim {
namespace {

namespace p = protocol;

constexpr double kPeriodS = 0.1;
constexpr hal::Micros kPeriodUs = 100'000;

/// The bus to the node: in this process, or SocketCAN with auv-fw behind it.
struct Link {
  std::unique_ptr<InProcessFirmware> in_process;
  std::unique_ptr<hal::SocketCanBus> socketcan;
  hal::CanBus* bus = nullptr;
  std::string error;
};

Link open_link(const MissionOptions& o) {
  Link link;
  if (o.bus == "loopback") {
    link.in_process = std::make_unique<InProcessFirmware>();
    link.bus = link.in_process.get();
    return link;
  }
  link.socketcan = std::make_unique<hal::SocketCanBus>();
  const hal::SocketCanBus::OpenResult r = link.socketcan->open(o.bus.c_str());
  if (!r.ok()) {
    link.error = "cannot open CAN interface '" + o.bus +
                 "': " + hal::SocketCanBus::describe(r.error) + " (" +
                 std::strerror(r.errno_value) + ")";
    return link;
  }
  link.bus = link.socketcan.get();
  return link;
}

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

node::NodeParameters node_parameters_for(const Scenario& scenario, const MissionOptions& options) {
  node::NodeParameters n;
  n.controller = options.controller;
  n.gains = options.gains;
  n.surge_ref_mps = static_cast<float>(scenario.surge_ref_mps);
  n.lookahead_factor = static_cast<float>(scenario.lookahead_factor);
  n.ilos = scenario.ilos;
  n.propeller =
      scenario.propeller == "stock" ? node::PropellerKind::kStock : node::PropellerKind::kPaper;
  return n;
}

core::AutopilotConfig autopilot_config_for(const Scenario& scenario,
                                           const MissionOptions& options) {
  return node::make_autopilot_config(node_parameters_for(scenario, options));
}

core::NavSample navigation_from_truth(const PlantState& truth, const Vec3& current_ned) {
  const Vec6 nu_r = relative_velocity(truth, current_ned);
  const Vec3 ground = Plant::velocity_ned(truth);
  const auto f = [](double x) { return static_cast<float>(x); };
  core::NavSample n;
  n.time_s = f(truth.time_s);
  n.north_m = f(truth.eta(0));
  n.east_m = f(truth.eta(1));
  n.depth_m = f(truth.eta(2));
  n.roll_rad = f(truth.eta(3));
  n.pitch_rad = f(truth.eta(4));
  n.yaw_rad = f(truth.eta(5));
  n.surge_mps = f(nu_r(0));
  n.sway_mps = f(nu_r(1));
  n.heave_mps = f(nu_r(2));
  n.roll_rate_rps = f(truth.nu(3));
  n.pitch_rate_rps = f(truth.nu(4));
  n.yaw_rate_rps = f(truth.nu(5));
  n.ground_north_mps = f(ground(0));
  n.ground_east_mps = f(ground(1));
  n.ground_down_mps = f(ground(2));
  n.valid = true;
  return n;
}

MissionResult run_mission(const Scenario& scenario, const MissionOptions& options,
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
  if (!lockstep && options.bus == "loopback") {
    result.error = "--tick realtime needs a CAN interface with auv-fw on it (--bus vcan0)";
    return result;
  }
  std::uint8_t path_id = node::builtin_path_id(scenario.path);
  if (path_id == node::path_id::kNone && options.bus != "loopback") {
    result.error =
        "the scenario's path is not built into auv-fw (built in: 1 paper-spiral); fly it in "
        "one process (--bus loopback)";
    return result;
  }
  Link link = open_link(options);
  if (link.bus == nullptr) {
    result.error = link.error;
    return result;
  }
  if (path_id == node::path_id::kNone) {
    if (!link.in_process->node().store_uploaded_path(scenario.path)) {
      result.error = "the node refused the scenario's path";
      return result;
    }
    path_id = node::path_id::kUploaded;
  }

  hal::LinuxClock clock;
  CanBridge bridge(*link.bus, clock);
  if (!bridge.listen()) {
    result.error = "the bus refused the simulator's receive filters";
    return result;
  }
  // Attempts and timeouts matter over SocketCAN only (in-process answers are immediate).
  const hal::Micros timeout_us = 200'000;
  const int first_attempts =
      std::max(1, static_cast<int>(std::lround(options.startup_timeout_s / 0.2)));
  const hal::Micros reply_timeout_us = static_cast<hal::Micros>(options.reply_timeout_s * 1e6);

  PlantConfig plant_config;
  plant_config.step_s = options.step_s;
  plant_config.limits.prop_limit_rpm =
      scenario.propeller == "stock" ? kStockPropLimitRpm : kPaperPropLimitRpm;
  Plant plant(plant_config);
  PlantState start;
  start.eta << scenario.start_north_m, scenario.start_east_m, scenario.start_depth_m, 0.0, 0.0,
      scenario.start_heading_rad;
  start.nu(0) = scenario.start_surge_mps;
  plant.reset(start);
  OceanCurrent current(scenario.current);

  // The session: any node to IDLE; in lockstep one tick in IDLE, which also lines up the
  // node's counter checks with this run's streams (a long-running auv-fw rejects the first
  // frame of each restarted stream); then parameters, path, RUN.
  std::string problem =
      expect_accepted(bridge, p::CmdMode{p::ModeRequest::Idle}, first_attempts, timeout_us,
                      "the IDLE command (is auv-fw running on " + options.bus + "?)");
  NodeReply reply;
  if (problem.empty() && lockstep) {
    for (int attempt = 0; attempt < 3 && !reply.status_received; ++attempt) {
      bridge.send_navigation(navigation_from_truth(plant.state(), current.velocity_ned()));
      bridge.send_sync(0);
      (void)bridge.await_tick(reply, timeout_us * 5);
    }
    if (!reply.status_received) {
      problem = "the firmware did not answer SYNC (is auv-fw running with --tick sync?)";
    }
  }
  const node::NodeParameters parameters = node_parameters_for(scenario, options);
  for (std::uint8_t id = 0; id < node::param::kCount && problem.empty(); ++id) {
    problem = expect_accepted(bridge, p::CmdParam{id, node::parameter_value(parameters, id)}, 5,
                              timeout_us, "parameter " + std::to_string(id));
  }
  if (problem.empty()) {
    problem = expect_accepted(bridge, p::CmdPath{path_id}, 5, timeout_us,
                              "path " + std::to_string(path_id));
  }
  if (problem.empty()) {
    problem =
        expect_accepted(bridge, p::CmdMode{p::ModeRequest::Run}, 5, timeout_us, "the RUN command");
  }
  if (!problem.empty()) {
    result.error = problem;
    return result;
  }
  result.configured = true;

  const int steps_per_tick = static_cast<int>(std::lround(kPeriodS / options.step_s));
  const int max_ticks = static_cast<int>(std::lround(scenario.duration_s / kPeriodS));
  const double cut_from_s = options.nav_cut_at_s;
  const double cut_to_s = options.nav_cut_at_s + options.nav_cut_for_s;
  hal::Micros deadline_us = clock.now_us() + kPeriodUs;
  double last_nav_s = -1.0;
  bool resume = false;
  p::NodeMode previous_mode = p::NodeMode::Run;
  for (int k = 0; k <= max_ticks; ++k) {
    MissionTick tick;
    tick.time_s = k * kPeriodS;
    tick.truth = plant.state();
    tick.truth.time_s = tick.time_s;
    tick.current_ned = current.velocity_ned();
    tick.surge_rel_mps = relative_velocity(tick.truth, tick.current_ned)(0);
    const core::NavSample nav = navigation_from_truth(tick.truth, tick.current_ned);
    // Compare with a tolerance of a hundredth of a tick: k * 0.1 is not exact.
    tick.nav_sent =
        !(cut_from_s >= 0.0 && tick.time_s > cut_from_s - 1e-3 && tick.time_s < cut_to_s - 1e-3);
    if (resume && tick.time_s >= cut_to_s + options.resume_after_s - 1e-3) {
      // The operator: the node is in failsafe with fresh navigation again, so ask for RUN.
      (void)bridge.command(p::CmdMode{p::ModeRequest::Run}, 5, timeout_us);
      if (result.run_command_at_s < 0.0) {
        result.run_command_at_s = tick.time_s;
      }
      resume = false;
    }
    if (tick.nav_sent) {
      bridge.send_navigation(nav);
      last_nav_s = tick.time_s;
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
    }
    tick.nav = CanBridge::as_received(nav);
    tick.autopilot = reply.autopilot;
    auto& t = tick.autopilot.telemetry;
    t.heading_error_rad = core::math::wrap_pi(tick.nav.yaw_rad - t.heading_ref_rad);
    tick.node = reply.node;
    tick.surfaced = plant.surfaced();

    const p::NodeMode mode = reply.node.mode;
    if (mode == p::NodeMode::Failsafe && previous_mode != p::NodeMode::Failsafe) {
      ++result.failsafe_entries;
      if (result.failsafe_at_s < 0.0) {
        result.failsafe_at_s = tick.time_s;
        result.last_nav_before_failsafe_s = last_nav_s;
      }
    }
    if (mode == p::NodeMode::Run && previous_mode == p::NodeMode::Failsafe &&
        result.resumed_at_s < 0.0) {
      result.resumed_at_s = tick.time_s;
    }
    constexpr std::uint8_t kNavFaults = p::fault::kNavStale | p::fault::kNavInvalid;
    resume = mode == p::NodeMode::Failsafe && (reply.node.fault_bits & kNavFaults) == 0;
    previous_mode = mode;

    on_tick(tick);
    ++result.ticks;
    result.end_time_s = tick.time_s;
    if (!plant.finite()) {
      result.error =
          "the plant state became non-finite at t = " + std::to_string(tick.time_s) + " s";
      break;
    }
    if (t.complete) {
      result.completed = true;
      break;
    }
    if (k == max_ticks)
      break;
    const core::ActuatorCommand& c = tick.autopilot.command;
    plant.advance(ActuatorCommand{c.rudder_rad, c.stern_rad, c.rpm_port, c.rpm_stbd}, current,
                  steps_per_tick);
  }
  // Leave the node idle (propellers stopped); it does not change the run.
  (void)bridge.command(p::CmdMode{p::ModeRequest::Idle}, 2, timeout_us);
  result.surfaced = plant.surfaced();
  result.first_surfaced_time_s = plant.first_surfaced_time_s();
  return result;
}

}  // namespace auv::sim
