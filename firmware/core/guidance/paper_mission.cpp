// The paper's spiral mission as a helix segment and a start pose.
#include "firmware/core/guidance/paper_mission.hpp"

namespace auv::core::inline AUV_CORE_VARIANT::guidance {

HelixSpec paper_spiral_spec() {
  HelixSpec spec;
  spec.centre_north_m = R(0);
  spec.centre_east_m = R(0);
  spec.radius_m = kPaperSpiralRadius_m;
  spec.start_bearing_rad = kPaperSpiralStartBearing_rad;
  spec.turns = kPaperSpiralTurns;
  spec.direction = TurnDirection::kClockwise;
  spec.start_depth_m = kPaperSpiralStartDepth_m;
  spec.depth_change_per_turn_m = kPaperSpiralDepthPerTurn_m;
  return spec;
}

SegmentResult make_paper_spiral() {
  return make_helix(paper_spiral_spec());
}

StartPose paper_start_pose() {
  StartPose pose;
  pose.position = NedPoint{R(0), kPaperSpiralRadius_m + R(5), kPaperSpiralStartDepth_m};
  pose.heading_rad = kPaperSpiralStartBearing_rad;
  return pose;
}

}  // namespace auv::core::inline AUV_CORE_VARIANT::guidance
