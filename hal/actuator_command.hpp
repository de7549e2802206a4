// One command to the actuators, in the units the actuators and the wire (ACT_COMMAND) use:
// the HAL's own type, whatever build of the controller core the node runs (float or fixed
// point), so that an actuator back end does not change with it.
//
// Signs (NPS AUV II): positive rudder turns to port, positive stern plane dives.
#pragma once

namespace auv::hal {

struct ActuatorCommand {
  float rpm_port = 0.0f;    ///< [rpm]
  float rpm_stbd = 0.0f;    ///< [rpm]
  float rudder_rad = 0.0f;  ///< [rad]
  float stern_rad = 0.0f;   ///< [rad]
};

}  // namespace auv::hal
