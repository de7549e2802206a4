// Everything the simulator plays around the firmware for one mission: the plant (with the
// scenario's model error), the ocean current, the navigation unit (with its errors), the
// actuators (with their offsets and faults) and the truth of path following. Both mission
// loops (the node over CAN, and the fixed-point core in its place) fly against it, so the
// uncertain bench is the same for both.
#pragma once

#include <optional>

#include "firmware/core/autopilot/autopilot.hpp"
#include "firmware/core/autopilot/nav_sample.hpp"
#include "firmware/node/mission_window.hpp"
#include "host_sim/mission/scenario.hpp"
#include "host_sim/mission/truth_track.hpp"
#include "host_sim/plant/ocean_current.hpp"
#include "host_sim/plant/plant.hpp"
#include "host_sim/uncertainty/actuator_faults.hpp"
#include "host_sim/uncertainty/navigation_errors.hpp"

namespace auv::sim {

/// The truth at one tick, before the command is applied.
struct WorldSample {
  double time_s = 0.0;
  PlantState truth;
  Vec3 current_ned = Vec3::Zero();  ///< at the vehicle's depth
  double surge_rel_mps = 0.0;       ///< u relative to the water
  TrackError track;                 ///< against the scenario's path
  bool nav_available = true;        ///< false: the navigation unit dropped this tick
  /// What the navigation unit reports (errors included), north and east relative to
  /// nav_origin, the grid point it moves with the vehicle (docs/protocol.md "Survey range").
  core::NavSample nav;
  node::GridOrigin nav_origin;
};

/// The navigation's grid origin: kept while the position is within kOriginFollowM of it in
/// north and east, else the grid point nearest the position.
inline constexpr double kOriginFollowM = 1500.0;
[[nodiscard]] node::GridOrigin follow_origin(node::GridOrigin origin, double north_m,
                                             double east_m);

/// The navigation channels of the truth (exact), SI units.
NavChannelValues nav_channels_from_truth(const PlantState& truth, const Vec3& current_ned);
/// A core NavSample (float) of channel values at time_s, north and east from origin.
core::NavSample nav_sample_from_channels(const NavChannelValues& v, double time_s,
                                         node::GridOrigin origin = {});

class SimulatedWorld {
 public:
  static constexpr double kPeriodS = 0.1;  ///< the node's tick

  /// step_s: the plant's RK4 step; period_s: the tick (a whole number of steps);
  /// actuators: the plant's actuators in place of the scenario's (e.g. ideal ones).
  SimulatedWorld(const Scenario& scenario, double step_s, double period_s = kPeriodS,
                 const std::optional<ActuatorLimits>& actuators = std::nullopt);

  /// Tick k (time k * period_s): the truth, the truth errors and the navigation unit's
  /// output. Call once per tick, k = 0, 1, 2, ...
  [[nodiscard]] WorldSample sample(int k);

  /// The actuators follow the command (through their offsets and faults) for one tick.
  void act(double t_s, const core::ActuatorCommand& command);

  [[nodiscard]] const Plant& plant() const { return plant_; }
  [[nodiscard]] const TruthTrack& track() const { return track_; }

 private:
  Plant plant_;
  OceanCurrent current_;
  NavigationErrorModel nav_errors_;
  ActuatorFaultModel actuators_;
  TruthTrack track_;
  double period_s_;
  int steps_per_tick_;
  node::GridOrigin nav_origin_{};
};

}  // namespace auv::sim
