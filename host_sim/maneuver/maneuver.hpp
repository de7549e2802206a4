// Open-loop manoeuvres of the plant: constant propeller speed, fin steps between two
// times, or a zigzag. The vehicle starts at rest at the origin, heading north, at a
// given depth; the run is sampled at 10 Hz.
#pragma once

#include <functional>
#include <optional>
#include <string>

#include "host_sim/plant/plant.hpp"

namespace auv::sim {

struct ManeuverSpec {
  double rpm = 0.0;                  ///< both propellers
  double rudder_deg = 0.0;           ///< held between from_s and until_s
  double stern_deg = 0.0;            ///< held between from_s and until_s
  double from_s = 0.0;               ///< T0
  std::optional<double> until_s;     ///< T1 (default: the end of the run)
  std::optional<double> zigzag_deg;  ///< rudder +-A, switched at +-A heading change
  CurrentConfig current{};
  double depth_m = 10.0;  ///< initial depth Z0
  double duration_s = 0.0;
  double prop_limit_rpm = kPaperPropLimitRpm;
  double step_s = 0.01;  ///< RK4 step; must divide the 0.1 s sample period
};

inline constexpr double kSamplePeriodS = 0.1;

/// Returns an empty string when the spec is valid, else a message naming the problem.
std::string validate(const ManeuverSpec& spec);

struct ManeuverResult {
  bool finite = true;     ///< false: the state became NaN/inf and the run stopped
  bool surfaced = false;  ///< the vehicle rose above z = 0 at some time
  double first_surfaced_time_s = 0.0;
  int samples = 0;
};

/// Runs a validated spec; `on_sample` sees the state at t = 0, 0.1, ..., duration.
ManeuverResult run_maneuver(const ManeuverSpec& spec,
                            const std::function<void(const PlantState&, bool surfaced)>& on_sample);

/// The zigzag rule as a small state machine (exposed for tests): the rudder starts at +A
/// and flips each time the heading has moved A past the initial heading on the side the
/// current rudder drives it to.
class ZigzagRule {
 public:
  ZigzagRule(double amplitude_rad, double initial_heading_rad);
  /// The rudder for the present heading [rad].
  double rudder_rad(double heading_rad);

 private:
  double amplitude_rad_;
  double initial_heading_rad_;
  double rudder_rad_;
  int next_side_ = 0;  ///< sign of the heading change that flips next; 0 until first flip
};

}  // namespace auv::sim
