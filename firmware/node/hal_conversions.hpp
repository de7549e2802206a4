// Between the HAL's types (hal/nav_sample.hpp, hal/actuator_command.hpp: the wire's units,
// one definition for every build) and the controller core's (core::NavSample,
// core::ActuatorCommand of the core's variant). The node's float build copies fields; the
// fixed build converts by the floats' bits (node_real.hpp), here and only here.
#pragma once

#include "firmware/core/autopilot/actuator_command.hpp"
#include "firmware/core/autopilot/nav_sample.hpp"
#include "firmware/core/variant.hpp"
#include "firmware/node/node_real.hpp"
#include "hal/actuator_command.hpp"
#include "hal/nav_sample.hpp"

namespace auv::node::inline AUV_CORE_VARIANT {

[[nodiscard]] inline core::NavSample to_core(const hal::NavSample& s) {
  core::NavSample c;
  c.time_s = real_of(s.time_s);
  c.north_m = real_of(s.north_m);
  c.east_m = real_of(s.east_m);
  c.depth_m = real_of(s.depth_m);
  c.roll_rad = real_of(s.roll_rad);
  c.pitch_rad = real_of(s.pitch_rad);
  c.yaw_rad = real_of(s.yaw_rad);
  c.surge_mps = real_of(s.surge_mps);
  c.sway_mps = real_of(s.sway_mps);
  c.heave_mps = real_of(s.heave_mps);
  c.roll_rate_rps = real_of(s.roll_rate_rps);
  c.pitch_rate_rps = real_of(s.pitch_rate_rps);
  c.yaw_rate_rps = real_of(s.yaw_rate_rps);
  c.ground_north_mps = real_of(s.ground_north_mps);
  c.ground_east_mps = real_of(s.ground_east_mps);
  c.ground_down_mps = real_of(s.ground_down_mps);
  c.valid = s.valid;
  return c;
}

[[nodiscard]] inline hal::ActuatorCommand to_hal(const core::ActuatorCommand& c) {
  return hal::ActuatorCommand{float_of(c.rpm_port), float_of(c.rpm_stbd), float_of(c.rudder_rad),
                              float_of(c.stern_rad)};
}

}  // namespace auv::node::inline AUV_CORE_VARIANT
