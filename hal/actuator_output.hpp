// The node's view of its actuators: one command per tick for both propellers and both fins.
//
// Implementations: the node's CAN output (ACT_COMMAND to the actuator nodes,
// firmware/node/can_actuator_output.hpp); a bare-metal board could drive PWM directly.
#pragma once

#include "hal/actuator_command.hpp"
#include "hal/io_status.hpp"

namespace auv::hal {

class ActuatorOutput {
 public:
  /// Hands one command to the actuators. kLater: it could not go out now (a full queue);
  /// kError: the path to the actuators failed. Either way the previous command stands.
  virtual IoStatus write(const ActuatorCommand& command) = 0;

 protected:
  ActuatorOutput() = default;
  ActuatorOutput(const ActuatorOutput&) = default;
  ActuatorOutput& operator=(const ActuatorOutput&) = default;
  ~ActuatorOutput() = default;
};

}  // namespace auv::hal
