// A point in the local NED earth frame (x north, y east, z down) [m].
#pragma once

#include "firmware/core/real.hpp"

namespace auv::core::inline AUV_CORE_VARIANT::guidance {

struct NedPoint {
  Real north_m = R(0);
  Real east_m = R(0);
  Real down_m = R(0);  ///< depth, positive down
};

}  // namespace auv::core::inline AUV_CORE_VARIANT::guidance
