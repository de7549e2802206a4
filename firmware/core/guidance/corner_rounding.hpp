// Corners flown, not overshot: where two straight legs meet at an angle, a tangent arc of
// radius R joins them (issue 11, part 3; docs/autopilot.md "Corners"). LOS switches legs
// only when the vehicle passes the end of one, so at a corner it turned late and overshot
// by up to 5.9 m; on the arc the heading reference gets the turn rate fed forward from
// the path's curvature and the vehicle starts turning where the arc starts.
//
// Geometry: a turn theta between the legs' courses; the tangent points lie T = R tan(theta/2)
// before and after the waypoint, the arc's centre R to the inside of both; the arc departs
// from the polyline by at most R (1 - cos(theta/2)). Depth runs linearly along the arc from
// the first leg's depth at its tangent point to the second's at its own, so a change of
// slope at the corner is spread over the arc as well.
#pragma once

#include <cstddef>
#include <span>

#include "firmware/core/guidance/path.hpp"
#include "firmware/core/guidance/path_segment.hpp"
#include "firmware/core/real.hpp"

namespace auv::core::inline AUV_CORE_VARIANT::guidance {

/// Turns below this are left as they are: the kink costs less than R (1 - cos) ~ 0 m.
inline constexpr double kMinRoundedTurnRad = 0.0174533;  // 1 deg

struct Corner {
  bool rounded = false;   ///< false: not two lines, or a turn below kMinRoundedTurnRad
  Real turn_rad = R(0);   ///< signed: > 0 to starboard (a clockwise arc)
  Real tangent_m = R(0);  ///< T: from the waypoint to each tangent point [m]
};

/// The corner where line `a` ends and line `b` begins (b starts at a's end), rounded with
/// radius_m > 0.
[[nodiscard]] Corner corner_between(const PathSegment& a, const PathSegment& b, Real radius_m);

enum class CornerError : std::uint8_t {
  kOk = 0,
  kLegTooShort,  ///< a leg is shorter than the tangents of the corners at its two ends
  kFull,         ///< the arcs do not fit the output path
};

struct [[nodiscard]] CornerResult {
  CornerError error = CornerError::kOk;
  std::size_t index = 0;  ///< kLegTooShort: the input segment whose leg is too short
};

/// The arc of a rounded corner, and the two legs' points where it starts and ends.
struct CornerArc {
  PathSegment arc;
  NedPoint start;  ///< on the first leg, T before the waypoint
  NedPoint end;    ///< on the second leg, T after it
};

/// Precondition: corner_between(a, b, radius_m).rounded.
[[nodiscard]] CornerArc corner_arc(const PathSegment& a, const PathSegment& b, Real radius_m);

/// Whether line `leg` holds the tangents of the corners at its two ends: `before` ends where
/// it starts, `after` starts where it ends (nullptr: no segment there). Not a line: true.
[[nodiscard]] bool leg_holds_corners(const PathSegment* before, const PathSegment& leg,
                                     const PathSegment* after, Real radius_m);

/// How many corners of `in` get an arc.
[[nodiscard]] std::size_t rounded_corners(std::span<const PathSegment> in, Real radius_m);

/// Whether every leg of `in` holds the tangents of its corners (the check a mission needs,
/// without building the rounded path).
[[nodiscard]] CornerResult check_corners(std::span<const PathSegment> in, Real radius_m);

/// `in` with every corner between two lines rounded (radius_m > 0); the other segments as
/// they are. `out` is emptied first; on an error it is left empty.
template <std::size_t kCapacity>
[[nodiscard]] CornerResult round_corners(std::span<const PathSegment> in, Real radius_m,
                                         Path<kCapacity>& out) {
  out.clear();
  const CornerResult fits = check_corners(in, radius_m);
  if (fits.error != CornerError::kOk) {
    return fits;
  }
  PathSegment pending{};  // the segment being emitted, its start moved by the corner before
  for (std::size_t i = 0; i < in.size(); ++i) {
    pending = in[i];
    if (i > 0 && corner_between(in[i - 1], in[i], radius_m).rounded) {
      pending.line.start = corner_arc(in[i - 1], in[i], radius_m).end;
    }
    CornerArc next{};
    const bool rounded_after =
        i + 1 < in.size() && corner_between(in[i], in[i + 1], radius_m).rounded;
    if (rounded_after) {
      next = corner_arc(in[i], in[i + 1], radius_m);
      pending.line.end = next.start;
    }
    // A leg that its two corners consume whole is left out (its tangents meet).
    const bool empty_leg =
        pending.kind == SegmentKind::kLine && !(segment_length_m(pending) > R(0.001));
    if (!empty_leg && out.add(pending) != PathError::kOk) {
      out.clear();
      return {CornerError::kFull, i};
    }
    if (rounded_after && out.add(next.arc) != PathError::kOk) {
      out.clear();
      return {CornerError::kFull, i};
    }
  }
  return {};
}

}  // namespace auv::core::inline AUV_CORE_VARIANT::guidance
