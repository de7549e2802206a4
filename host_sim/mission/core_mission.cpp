// The mission loop of a core flown in the node's place.
#include "host_sim/mission/core_mission.hpp"

#include <cmath>
#include <string>

#include "firmware/core/math.hpp"
#include "host_sim/mission/simulated_world.hpp"

namespace auv::sim {
namespace p = protocol;

MissionResult run_core_mission(const Scenario& scenario, const MissionOptions& options,
                               const CoreLoop& loop, const CoreStep& step,
                               const std::function<void(const MissionTick&)>& on_tick) {
  MissionResult result;
  result.configured = true;
  SimulatedWorld world(scenario, options.step_s, loop.period_s, loop.actuators);
  result.path_length_m = world.track().length_m();

  const int max_ticks = static_cast<int>(std::lround(scenario.duration_s / loop.period_s));
  core::AutopilotOutput last_output{};
  for (int k = 0; k <= max_ticks; ++k) {
    const WorldSample w = world.sample(k);
    MissionTick tick;
    tick.time_s = w.time_s;
    tick.truth = w.truth;
    tick.current_ned = w.current_ned;
    tick.surge_rel_mps = w.surge_rel_mps;
    tick.track = w.track;
    // A dropped tick: the core does not step and the last command holds, as in the node.
    tick.nav_sent = w.nav_available || k == 0;
    tick.nav = w.nav;
    tick.nav_origin = w.nav_origin;
    if (tick.nav_sent) {
      const core::AutopilotOutput out = step(tick.nav, tick.nav_origin);
      last_output = out;
    }
    tick.autopilot = last_output;
    auto& t = tick.autopilot.telemetry;
    t.heading_error_rad = core::math::wrap_pi(tick.nav.yaw_rad - t.heading_ref_rad);
    tick.node.mode = p::NodeMode::Run;  // no node: the core itself, always running
    tick.surfaced = world.plant().surfaced();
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
    if (t.complete) {
      result.node_completed = true;
      break;
    }
    if (k == max_ticks) {
      break;
    }
    world.act(tick.time_s, tick.autopilot.command);
  }
  result.completed = result.node_completed &&
                     result.final_progress_m >= result.path_length_m - kCompletionToleranceM;
  result.surfaced = world.plant().surfaced();
  result.first_surfaced_time_s = world.plant().first_surfaced_time_s();
  return result;
}

}  // namespace auv::sim
