// The paper's spiral mission (PAPER_NOTES section 6): a helix about the origin, radius
// 30 m, clockwise seen from above, starting at bearing 90 deg (the point (0, 30)) at
// 0.5 m depth, 10 m deeper per turn, three turns; the vehicle starts at rest at
// (0, 35, 0.5) m heading 90 deg (5 m outside the circle, pointing radially outwards).
#pragma once

#include "firmware/core/guidance/ned.hpp"
#include "firmware/core/guidance/path_segment.hpp"
#include "firmware/core/math.hpp"
#include "firmware/core/real.hpp"

namespace auv::core::inline AUV_CORE_VARIANT::guidance {

inline constexpr Real kPaperSpiralRadius_m = R(30);
inline constexpr Real kPaperSpiralStartBearing_rad = R(0.5) * math::kPi;
inline constexpr Real kPaperSpiralStartDepth_m = R(0.5);
inline constexpr Real kPaperSpiralDepthPerTurn_m = R(10);
inline constexpr Real kPaperSpiralTurns = R(3);
inline constexpr Real kPaperSurgeSpeed_mps = R(1.8);

struct StartPose {
  NedPoint position;
  Real heading_rad = R(0);
};

/// The spiral's parameters (centre at the origin, clockwise).
[[nodiscard]] HelixSpec paper_spiral_spec();

/// The spiral as one helix segment.
[[nodiscard]] SegmentResult make_paper_spiral();

/// (0, 35, 0.5) m, heading 90 deg.
[[nodiscard]] StartPose paper_start_pose();

}  // namespace auv::core::inline AUV_CORE_VARIANT::guidance
