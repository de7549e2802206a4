// The fixed-point core in the mission loop, in the node's place.
#include "host_sim/mission/fixed_core_mission.hpp"

#include "firmware/core/fixed/fixed_core_autopilot.hpp"
#include "firmware/node/path_store.hpp"
#include "host_sim/mission/core_mission.hpp"
#include "host_sim/mission/mission_upload.hpp"

namespace auv::sim {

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
  // The path as the node flies it: a built-in one as it is, any other as an upload of it
  // (cm, urad on the wire), through the node's window near the vehicle (mission_window.hpp),
  // moved with the navigation's origin.
  const WireMissionResult wire = wire_mission(scenario.path, scenario.surge_ref_mps, 100.0, 0);
  const bool built_in = node::builtin_path_id(scenario.path) != node::path_id::kNone;
  if (!built_in && !wire.error.empty()) {
    result.error = wire.error;
    return result;
  }
  node::MissionWindow window;
  const node::WindowResult started =
      built_in ? window.start_local(scenario.path, static_cast<float>(scenario.corner_radius_m),
                                    node::GridOrigin{})
               : window.start(wire.mission.active(), static_cast<float>(scenario.corner_radius_m),
                              node::GridOrigin{});
  if (started != node::WindowResult::kOk ||
      autopilot.set_path(window.pieces()) != core::AutopilotError::kOk) {
    result.error = "the fixed-point autopilot refused the path";
    return result;
  }
  CoreLoop loop;  // the node's 10 Hz, through the wire, the scenario's actuators
  bool window_followed = true;
  MissionResult flown = run_core_mission(
      scenario, options, loop,
      [&](const core::NavSample& nav, node::GridOrigin origin) {
        node::move_origin(window, autopilot, origin);
        core::AutopilotOutput out = autopilot.step(nav);
        window_followed = node::follow_window(window, autopilot, out.telemetry) && window_followed;
        return out;
      },
      on_tick);
  if (!window_followed && flown.error.empty()) {
    flown.error = "the fixed-point autopilot refused a window of the mission";
  }
  return flown;
}

}  // namespace auv::sim
