// What the autopilot is told each tick: one navigation sample.
//
// Body velocity is relative to the water (speed log / water-track DVL); the velocity over
// ground is in NED (bottom-track DVL / INS). Their difference is the current the vehicle
// sees; guidance uses the ground velocity for the crab angle, the controllers the water
// velocity (thrust balances drag through the water).
#pragma once

#include "firmware/core/real.hpp"

namespace auv::core::inline AUV_CORE_VARIANT {

struct NavSample {
  Real time_s = R(0);
  Real north_m = R(0);
  Real east_m = R(0);
  Real depth_m = R(0);  ///< positive down
  Real roll_rad = R(0);
  Real pitch_rad = R(0);  ///< nose up positive
  Real yaw_rad = R(0);    ///< from north, clockwise positive
  Real surge_mps = R(0);  ///< u relative to the water
  Real sway_mps = R(0);   ///< v relative to the water
  Real heave_mps = R(0);  ///< w relative to the water
  Real roll_rate_rps = R(0);
  Real pitch_rate_rps = R(0);
  Real yaw_rate_rps = R(0);
  Real ground_north_mps = R(0);
  Real ground_east_mps = R(0);
  Real ground_down_mps = R(0);
  bool valid = false;
};

}  // namespace auv::core::inline AUV_CORE_VARIANT
