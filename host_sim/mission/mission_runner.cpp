// The in-process mission loop.
#include "host_sim/mission/mission_runner.hpp"

#include <cmath>

namespace auv::sim {

core::AutopilotConfig autopilot_config_for(const Scenario& scenario,
                                           const MissionOptions& options) {
  core::AutopilotConfig c = core::AutopilotConfig::make(options.controller, options.gains);
  c.surge_ref_mps = static_cast<float>(scenario.surge_ref_mps);
  c.guidance.los.lookahead_factor = static_cast<float>(scenario.lookahead_factor);
  c.guidance.los.integral_enabled = scenario.ilos;
  if (scenario.propeller == "stock") {
    c.use_propellers(core::control::PropellerMapConfig::nps_auv2_stock());
  }
  return c;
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
  core::Autopilot autopilot;
  if (autopilot.configure(autopilot_config_for(scenario, options)) != core::AutopilotError::kOk) {
    result.error = "the autopilot refused its configuration";
    return result;
  }
  if (autopilot.set_path(scenario.path) != core::AutopilotError::kOk) {
    result.error = "the autopilot refused the path";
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

  constexpr double kPeriodS = 0.1;
  const int steps_per_tick = static_cast<int>(std::lround(kPeriodS / options.step_s));
  const int max_ticks = static_cast<int>(std::lround(scenario.duration_s / kPeriodS));
  for (int k = 0; k <= max_ticks; ++k) {
    MissionTick tick;
    tick.time_s = k * kPeriodS;
    tick.truth = plant.state();
    tick.truth.time_s = tick.time_s;
    tick.current_ned = current.velocity_ned();
    tick.surge_rel_mps = relative_velocity(tick.truth, tick.current_ned)(0);
    tick.nav = navigation_from_truth(tick.truth, tick.current_ned);
    tick.autopilot = autopilot.step(tick.nav);
    tick.surfaced = plant.surfaced();
    on_tick(tick);
    ++result.ticks;
    result.end_time_s = tick.time_s;
    if (!plant.finite()) {
      result.error =
          "the plant state became non-finite at t = " + std::to_string(tick.time_s) + " s";
      break;
    }
    if (tick.autopilot.telemetry.complete) {
      result.completed = true;
      break;
    }
    if (k == max_ticks)
      break;
    const core::ActuatorCommand& c = tick.autopilot.command;
    plant.advance(ActuatorCommand{c.rudder_rad, c.stern_rad, c.rpm_port, c.rpm_stbd}, current,
                  steps_per_tick);
  }
  result.surfaced = plant.surfaced();
  result.first_surfaced_time_s = plant.first_surfaced_time_s();
  return result;
}

}  // namespace auv::sim
