// Flies a scenario: the plant plays the vehicle, a sensor model turns its state into
// navigation samples, the autopilot turns those into actuator commands, at 10 Hz.
#pragma once

#include <functional>
#include <string>

#include "firmware/core/autopilot/autopilot.hpp"
#include "host_sim/mission/scenario.hpp"
#include "host_sim/plant/plant.hpp"

namespace auv::sim {

struct MissionOptions {
  core::ControllerKind controller = core::ControllerKind::kAdaptive;
  core::GainPreset gains = core::GainPreset::kTuned;
  double step_s = 0.01;  ///< plant RK4 step
};

/// Everything known at one tick, for the log and the metrics.
struct MissionTick {
  double time_s = 0.0;
  PlantState truth;          ///< at time_s, before the command is applied
  double surge_rel_mps = 0;  ///< u relative to the water
  Vec3 current_ned = Vec3::Zero();
  core::NavSample nav;
  core::AutopilotOutput autopilot;
  bool surfaced = false;
};

struct MissionResult {
  bool configured = false;
  std::string error;       ///< set when the run could not start or broke off
  bool completed = false;  ///< the end of the path was reached
  bool surfaced = false;
  double first_surfaced_time_s = 0.0;
  double end_time_s = 0.0;
  int ticks = 0;
};

/// The autopilot configuration a scenario and options give (also used by the firmware
/// node so both fly the same thing).
core::AutopilotConfig autopilot_config_for(const Scenario& scenario, const MissionOptions& options);

/// The sensor model: exact truth (the 6-DOF state), as the float NavSample of the core.
core::NavSample navigation_from_truth(const PlantState& truth, const Vec3& current_ned);

/// Runs until the path is complete or the scenario's duration; `on_tick` sees every tick.
MissionResult run_mission(const Scenario& scenario, const MissionOptions& options,
                          const std::function<void(const MissionTick&)>& on_tick);

}  // namespace auv::sim
