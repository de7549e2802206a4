// What the actuators do with the autopilot's command: a fin that sits off its commanded
// angle, a fin that sticks, a propeller that stops. Between ACT_COMMAND and the plant.
#pragma once

#include "host_sim/plant/actuators.hpp"
#include "host_sim/uncertainty/perturbations.hpp"

namespace auv::sim {

class ActuatorFaultModel {
 public:
  explicit ActuatorFaultModel(const ActuatorErrors& errors) : errors_(errors) {}

  /// The command the actuators follow from t_s on, given the autopilot's command and the
  /// actuators' state at t_s. A stuck fin is commanded, from its fault time on, to the
  /// position it had then: its servo holds it there.
  [[nodiscard]] ActuatorCommand applied(double t_s, const ActuatorCommand& cmd,
                                        const ActuatorState& actual);

  [[nodiscard]] bool fin_stuck() const { return stuck_; }

 private:
  ActuatorErrors errors_;
  bool stuck_ = false;
  double stuck_angle_rad_ = 0.0;
};

}  // namespace auv::sim
