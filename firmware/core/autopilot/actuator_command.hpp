// What the autopilot asks of the actuators each tick.
//
// Signs (NPS AUV II): positive rudder turns to port, positive stern plane dives.
#pragma once

#include "firmware/core/real.hpp"

namespace auv::core::inline AUV_CORE_VARIANT {

struct ActuatorCommand {
  Real rpm_port = R(0);
  Real rpm_stbd = R(0);
  Real rudder_rad = R(0);
  Real stern_rad = R(0);
};

/// The safe command of the failsafe: propellers stopped, rudder centred, stern plane to
/// rise (negative: nose up).
constexpr ActuatorCommand failsafe_command(Real stern_rise_rad) {
  return ActuatorCommand{R(0), R(0), R(0), -stern_rise_rad};
}

}  // namespace auv::core::inline AUV_CORE_VARIANT
