// Helpers shared by the plant physics tests.
#pragma once

#include "host_sim/plant/plant.hpp"

namespace auv::sim::test {

/// A plant at rest at depth `depth_m`, heading north, with the default (paper) limits.
inline Plant plant_at_rest(double depth_m = 50.0, double step_s = 0.01) {
  PlantConfig config;
  config.step_s = step_s;
  Plant plant(config);
  PlantState s;
  s.eta(2) = depth_m;
  plant.reset(s);
  return plant;
}

/// Runs `seconds` with a fixed command and a constant NED current.
inline void run_for(Plant& plant, const ActuatorCommand& cmd, double seconds,
                    const Vec3& current_ned = Vec3::Zero()) {
  const int steps = static_cast<int>(seconds / plant.config().step_s + 0.5);
  for (int i = 0; i < steps; ++i) {
    plant.step(cmd, current_ned);
  }
}

inline ActuatorCommand both_props(double rpm) {
  ActuatorCommand c;
  c.rpm_port = c.rpm_stbd = rpm;
  return c;
}

}  // namespace auv::sim::test
