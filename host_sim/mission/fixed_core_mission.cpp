// The fixed-point core in the mission loop, in the node's place.
#include "host_sim/mission/fixed_core_mission.hpp"

#include <cmath>
#include <string>

#include "firmware/core/fixed/fixed_core_autopilot.hpp"
#include "firmware/core/math.hpp"
#include "firmware/node/telemetry_frames.hpp"
#include "firmware/protocol/codec.hpp"
#include "host_sim/mission/can_bridge.hpp"

namespace auv::sim {
namespace {

namespace p = protocol;

constexpr double kPeriodS = 0.1;

/// A message through its frame and back, as it crosses the bus.
template <class M>
M over_the_wire(const M& m) {
  return p::decode<M>(p::encode(m, 0).frame).message;
}

}  // namespace

core::AutopilotSetup autopilot_setup_for(const Scenario& scenario, const MissionOptions& options) {
  core::AutopilotSetup s;
  s.controller = options.controller;
  s.gains = options.gains;
  s.surge_ref_mps = static_cast<float>(scenario.surge_ref_mps);
  s.lookahead_factor = static_cast<float>(scenario.lookahead_factor);
  s.ilos = scenario.ilos;
  s.stock_propellers = scenario.propeller == "stock";
  return s;
}

core::AutopilotOutput as_decoded(const core::AutopilotOutput& out) {
  core::AutopilotOutput decoded;
  p::ActCommand act;
  act.port_rpm = out.command.rpm_port;
  act.starboard_rpm = out.command.rpm_stbd;
  act.rudder_rad = out.command.rudder_rad;
  act.stern_plane_rad = out.command.stern_rad;
  const p::ActCommand m = over_the_wire(act);
  decoded.command = {m.port_rpm, m.starboard_rpm, m.rudder_rad, m.stern_plane_rad};
  const node::TelemetryFrames f = node::telemetry_frames(out.telemetry);
  core::AutopilotTelemetry& t = decoded.telemetry;
  node::apply(over_the_wire(f.tracking), t);
  node::apply(over_the_wire(f.adaptive), t);
  node::apply(over_the_wire(f.steering), t);
  node::apply(over_the_wire(f.guidance), t);
  node::apply(over_the_wire(f.heading), t);
  node::apply(over_the_wire(f.control), t);
  return decoded;
}

MissionResult run_fixed_core_mission(const Scenario& scenario, const MissionOptions& options,
                                     const std::function<void(const MissionTick&)>& on_tick) {
  MissionResult result;
  if (options.bus != "loopback" || options.tick != TickSource::kSync) {
    result.error =
        "--core fixed flies in this process (--bus loopback, --tick sync): the node and auv-fw "
        "are built on the float core";
    return result;
  }
  if (options.nav_cut_at_s >= 0.0) {
    result.error =
        "--core fixed runs without the node, whose watchdog a navigation cut tests: leave out "
        "--nav-cut-at-s";
    return result;
  }
  core::FixedCoreAutopilot autopilot;
  if (autopilot.configure(autopilot_setup_for(scenario, options)) != core::AutopilotError::kOk) {
    result.error = "the fixed-point autopilot refused its configuration";
    return result;
  }
  if (autopilot.set_path(scenario.path) != core::AutopilotError::kOk) {
    result.error = "the fixed-point autopilot refused the path";
    return result;
  }
  result.configured = true;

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

  const int steps_per_tick = static_cast<int>(std::lround(kPeriodS / options.step_s));
  const int max_ticks = static_cast<int>(std::lround(scenario.duration_s / kPeriodS));
  for (int k = 0; k <= max_ticks; ++k) {
    MissionTick tick;
    tick.time_s = k * kPeriodS;
    tick.truth = plant.state();
    tick.truth.time_s = tick.time_s;
    tick.current_ned = current.velocity_ned();
    tick.surge_rel_mps = relative_velocity(tick.truth, tick.current_ned)(0);
    tick.nav = CanBridge::as_received(navigation_from_truth(tick.truth, tick.current_ned));
    tick.autopilot = as_decoded(autopilot.step(tick.nav));
    auto& t = tick.autopilot.telemetry;
    t.heading_error_rad = core::math::wrap_pi(tick.nav.yaw_rad - t.heading_ref_rad);
    tick.node.mode = p::NodeMode::Run;  // no node: the core itself, always running
    tick.surfaced = plant.surfaced();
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
    if (k == max_ticks) {
      break;
    }
    const core::ActuatorCommand& c = tick.autopilot.command;
    plant.advance(ActuatorCommand{c.rudder_rad, c.stern_rad, c.rpm_port, c.rpm_stbd}, current,
                  steps_per_tick);
  }
  result.surfaced = plant.surfaced();
  result.first_surfaced_time_s = plant.first_surfaced_time_s();
  return result;
}

}  // namespace auv::sim
