// The paper's own conditions: the float core alone at 0.01 s with ideal actuators.
#include "host_sim/mission/paper_conditions.hpp"

#include <cmath>

#include "host_sim/mission/core_mission.hpp"

namespace auv::sim {
namespace {

/// What the conditions exclude, or "".
std::string refusal(const Scenario& scenario, const MissionOptions& o) {
  if (o.core != CoreKind::kFloat) {
    return "--paper-conditions flies the float core (the fixed-point formats are sized for "
           "the limited actuators)";
  }
  if (o.bus != "loopback" || o.tick != TickSource::kSync || o.nav_cut_at_s >= 0.0) {
    return "--paper-conditions flies the core alone in this process: no --bus, no --tick "
           "realtime, no --nav-cut-at-s";
  }
  if (!scenario.navigation.exact() || !scenario.actuators.nominal()) {
    return "--paper-conditions assumes exact navigation and ideal actuators: the scenario "
           "sets [navigation] or [actuators] errors";
  }
  if (!(o.paper_fin_limit_rad > 0.0)) {
    return "the fins' range must be > 0 (infinite: no limit)";
  }
  const double steps = o.paper_period_s / o.step_s;
  if (!(o.paper_period_s > 0.0 && std::isfinite(o.paper_period_s) && steps >= 1.0 &&
        std::fabs(steps - std::round(steps)) < 1e-9)) {
    return "the control period must be a whole number (>= 1) of plant steps of " +
           std::to_string(o.step_s) + " s";
  }
  return "";
}

}  // namespace

core::AutopilotConfig paper_conditions_config(const Scenario& scenario,
                                              const MissionOptions& options) {
  core::AutopilotConfig c = autopilot_config_for(scenario, options);
  c.use_period(static_cast<float>(options.paper_period_s));
  // The propeller map first: use_propellers derives the shaper's rpm limit and both speed
  // laws' thrust limits from it.
  core::control::PropellerMapConfig propellers = c.propellers;
  propellers.rpm_max = kOpenLimit;
  c.use_propellers(propellers);
  const float fin = std::isfinite(options.paper_fin_limit_rad)
                        ? static_cast<float>(options.paper_fin_limit_rad)
                        : kOpenLimit;
  c.limits.fin_limit_rad = fin;
  c.limits.fin_rate_limit_rps = kOpenLimit;
  c.limits.rpm_rate_limit_per_s = kOpenLimit;
  c.diving.stern_limit_rad = fin;
  c.steering.rudder_limit_rad = fin;
  c.baseline_depth.pitch_pid.output_min = -fin;
  c.baseline_depth.pitch_pid.output_max = fin;
  c.baseline_heading.pid.output_min = -fin;
  c.baseline_heading.pid.output_max = fin;
  return c;
}

MissionResult run_paper_conditions_mission(const Scenario& scenario, const MissionOptions& options,
                                           const std::function<void(const MissionTick&)>& on_tick) {
  MissionResult result;
  result.error = refusal(scenario, options);
  if (!result.error.empty()) {
    return result;
  }
  core::Autopilot autopilot;
  if (autopilot.configure(paper_conditions_config(scenario, options)) !=
      core::AutopilotError::kOk) {
    result.error = "the autopilot refused its paper-conditions configuration";
    return result;
  }
  if (autopilot.set_path(scenario.path) != core::AutopilotError::kOk) {
    result.error = "the autopilot refused the path";
    return result;
  }
  CoreLoop loop;
  loop.period_s = options.paper_period_s;
  loop.actuators = ideal_actuator_limits(options.paper_fin_limit_rad);
  // Nothing quantised: the scenario's path itself, moved with the navigation's origin.
  node::GridOrigin origin{};
  return run_core_mission(
      scenario, options, loop,
      [&](const core::NavSample& nav, node::GridOrigin now) {
        if (!(now == origin)) {
          autopilot.shift_origin((now.north_km - origin.north_km) * 1000,
                                 (now.east_km - origin.east_km) * 1000);
          origin = now;
        }
        return autopilot.step(nav);
      },
      on_tick);
}

}  // namespace auv::sim
