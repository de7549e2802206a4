// Between the HAL's types (hal/nav_sample.hpp, hal/actuator_command.hpp: the wire's units,
// one definition for every build) and the controller core's (core::NavSample,
// core::ActuatorCommand of the core's variant). The node's float build copies fields; a
// node on another representation converts here, and only here.
#pragma once

#include "firmware/core/autopilot/actuator_command.hpp"
#include "firmware/core/autopilot/nav_sample.hpp"
#include "firmware/core/variant.hpp"
#include "hal/actuator_command.hpp"
#include "hal/nav_sample.hpp"

namespace auv::node::inline AUV_CORE_VARIANT {

[[nodiscard]] inline core::NavSample to_core(const hal::NavSample& s) {
  core::NavSample c;
  c.time_s = s.time_s;
  c.north_m = s.north_m;
  c.east_m = s.east_m;
  c.depth_m = s.depth_m;
  c.roll_rad = s.roll_rad;
  c.pitch_rad = s.pitch_rad;
  c.yaw_rad = s.yaw_rad;
  c.surge_mps = s.surge_mps;
  c.sway_mps = s.sway_mps;
  c.heave_mps = s.heave_mps;
  c.roll_rate_rps = s.roll_rate_rps;
  c.pitch_rate_rps = s.pitch_rate_rps;
  c.yaw_rate_rps = s.yaw_rate_rps;
  c.ground_north_mps = s.ground_north_mps;
  c.ground_east_mps = s.ground_east_mps;
  c.ground_down_mps = s.ground_down_mps;
  c.valid = s.valid;
  return c;
}

[[nodiscard]] inline hal::ActuatorCommand to_hal(const core::ActuatorCommand& c) {
  return hal::ActuatorCommand{c.rpm_port, c.rpm_stbd, c.rudder_rad, c.stern_rad};
}

}  // namespace auv::node::inline AUV_CORE_VARIANT
