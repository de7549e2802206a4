// The fixed-point core in the mission loop, in the node's place.
#include "host_sim/mission/fixed_core_mission.hpp"

#include "firmware/core/fixed/fixed_core_autopilot.hpp"
#include "host_sim/mission/core_mission.hpp"

namespace auv::sim {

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
  CoreLoop loop;  // the node's 10 Hz, through the wire, the scenario's actuators
  return run_core_mission(
      scenario, options, loop, [&](const core::NavSample& nav) { return autopilot.step(nav); },
      on_tick);
}

}  // namespace auv::sim
