// ActuatorCommand -> ACT_COMMAND.
#include "firmware/node/can_actuator_output.hpp"

#include "firmware/protocol/messages.hpp"

namespace auv::node::inline AUV_CORE_VARIANT {

hal::IoStatus CanActuatorOutput::write(const hal::ActuatorCommand& command) {
  protocol::ActCommand m;
  m.port_rpm = command.rpm_port;
  m.starboard_rpm = command.rpm_stbd;
  m.rudder_rad = command.rudder_rad;
  m.stern_plane_rad = command.stern_rad;
  const SendResult r = sender_.send(m);
  last_saturated_ = r.saturated;
  return r.status;
}

}  // namespace auv::node::inline AUV_CORE_VARIANT
