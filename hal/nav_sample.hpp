// One navigation sample as the navigation unit reports it (the NAV_* frames' units): the
// HAL's own type, whatever build of the controller core the node runs, so that a
// navigation back end does not change with it (the node converts it for its core).
#pragma once

namespace auv::hal {

struct NavSample {
  float time_s = 0.0f;
  float north_m = 0.0f;  ///< from the grid origin of the reading (NavReading)
  float east_m = 0.0f;
  float depth_m = 0.0f;  ///< positive down
  float roll_rad = 0.0f;
  float pitch_rad = 0.0f;  ///< nose up positive
  float yaw_rad = 0.0f;    ///< from north, clockwise positive
  float surge_mps = 0.0f;  ///< u relative to the water
  float sway_mps = 0.0f;   ///< v relative to the water
  float heave_mps = 0.0f;  ///< w relative to the water
  float roll_rate_rps = 0.0f;
  float pitch_rate_rps = 0.0f;
  float yaw_rate_rps = 0.0f;
  float ground_north_mps = 0.0f;
  float ground_east_mps = 0.0f;
  float ground_down_mps = 0.0f;
  bool valid = false;
};

}  // namespace auv::hal
