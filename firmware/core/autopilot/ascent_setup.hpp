// The ascent's configuration as the node's boot configuration carries it (node_parameters.hpp
// NodeConfig): plain floats outside variant.hpp's namespaces, so that the float and the
// fixed build of the node take the same type, as AutopilotSetup is. Each build makes its
// core::AscentConfig from it (ascent_config, ascent.hpp), the fixed build by the floats'
// bits. The defaults are the ascent's (ascent.hpp says what each is).
#pragma once

namespace auv::core {

struct AscentSetup {
  float rpm = 1500.0f;
  float pitch_rad = 0.35f;
  float pitch_gain = 1.5f;
  float pitch_rate_gain = 1.0f;
  float heading_gain = 1.0f;
  float yaw_rate_gain = 1.0f;
  float fin_limit_rad = 0.349f;
  float surface_depth_m = 0.5f;
  float open_loop_rpm = 1500.0f;
  float open_loop_stern_rad = 0.0873f;
  float open_loop_time_s = 180.0f;
};

}  // namespace auv::core
