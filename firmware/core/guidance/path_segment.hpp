// Path primitives: straight lines between 3D waypoints, circular arcs and helices.
//
// One tagged type (`PathSegment`) covers all three: a helix is an arc whose depth changes
// linearly with the swept arc length, a circular arc is a helix with no depth change.
// Conventions: NED (x north, y east, z down), bearings and courses from north, clockwise
// positive, wrapped to (-pi, pi]. Progress s along a segment is measured in the horizontal
// plane (the plane in which LOS steers); depth is a function of it, z_d(s).
//
// Geometry of a query (paper Sec. 3.3.1, eq. 43):
//   line:  alpha = atan2(y1 - y0, x1 - x0), s = (p - p0) . t, e_y = -(x - x0) sin(alpha)
//          + (y - y0) cos(alpha), both against the supporting (infinite) line
//   arc:   closest point c + R (cos(phi), sin(phi)) with phi the bearing of the vehicle from
//          the centre; alpha = phi + pi/2 clockwise, phi - pi/2 counter-clockwise (the tangent
//          at the closest point); e_y from the same formula, which reduces to R - rho
//          (clockwise) or rho - R (counter-clockwise), rho = horizontal distance to the centre.
// e_y > 0: the vehicle is to the right (starboard) of the path direction.
#pragma once

#include <cstdint>

#include "firmware/core/guidance/ned.hpp"
#include "firmware/core/real.hpp"

namespace auv::core::inline AUV_CORE_VARIANT::guidance {

/// Why a segment or a path was refused. Every factory and `Path::add` returns one.
enum class PathError : std::uint8_t {
  kOk = 0,
  kFull,          ///< the path is at capacity
  kZeroLength,    ///< line waypoints coincide in the horizontal plane
  kZeroRadius,    ///< arc radius not > 0
  kBadSweep,      ///< arc sweep (or number of turns) not > 0
  kNotFinite,     ///< a NaN or an infinity among the parameters
  kBadDirection,  ///< turn direction is not one of the enumerators
  kBadKind,       ///< segment kind is not one of the enumerators
};

enum class SegmentKind : std::uint8_t {
  kLine,
  kArc,  ///< circular arc or helix
};

/// Sense of rotation seen from above (looking down the z axis).
enum class TurnDirection : std::uint8_t {
  kClockwise,         ///< bearing from the centre increases: a right-hand turn
  kCounterClockwise,  ///< bearing from the centre decreases: a left-hand turn
};

struct LineGeometry {
  NedPoint start;
  NedPoint end;
};

struct ArcGeometry {
  Real centre_north_m = R(0);
  Real centre_east_m = R(0);
  Real radius_m = R(0);
  Real start_bearing_rad = R(0);  ///< bearing of the start point seen from the centre
  Real sweep_rad = R(0);          ///< > 0, may exceed 2 pi (a multi-turn helix)
  TurnDirection direction = TurnDirection::kClockwise;
  Real start_depth_m = R(0);
  Real depth_change_per_turn_m = R(0);  ///< > 0 descends; 0 for a flat arc
};

/// Tagged segment: `kind` says which of `line` / `arc` is meaningful.
struct PathSegment {
  SegmentKind kind = SegmentKind::kLine;
  LineGeometry line;
  ArcGeometry arc;
};

struct [[nodiscard]] SegmentResult {
  PathError error = PathError::kOk;
  PathSegment segment;
};

/// Parameters of a flat circular arc.
struct ArcSpec {
  Real centre_north_m = R(0);
  Real centre_east_m = R(0);
  Real radius_m = R(0);
  Real start_bearing_rad = R(0);
  Real sweep_rad = R(0);  ///< > 0; the sense comes from `direction`
  TurnDirection direction = TurnDirection::kClockwise;
  Real depth_m = R(0);
};

/// Parameters of a helix (depth linear in swept angle).
struct HelixSpec {
  Real centre_north_m = R(0);
  Real centre_east_m = R(0);
  Real radius_m = R(0);
  Real start_bearing_rad = R(0);
  Real turns = R(0);  ///< > 0, fractional turns allowed
  TurnDirection direction = TurnDirection::kClockwise;
  Real start_depth_m = R(0);
  Real depth_change_per_turn_m = R(0);
};

[[nodiscard]] SegmentResult make_line(const NedPoint& start, const NedPoint& end);
[[nodiscard]] SegmentResult make_arc(const ArcSpec& spec);
[[nodiscard]] SegmentResult make_helix(const HelixSpec& spec);

/// kOk when the segment can be followed (see `PathError`).
[[nodiscard]] PathError validate(const PathSegment& segment);

/// Horizontal length [m] (the range of the progress s).
[[nodiscard]] Real segment_length_m(const PathSegment& segment);
[[nodiscard]] NedPoint segment_start(const PathSegment& segment);
[[nodiscard]] NedPoint segment_end(const PathSegment& segment);

/// The segment as seen from an origin moved by (north_m, east_m): its horizontal positions
/// less that shift. Exact in both builds for whole metres within the Real's range.
void translate(PathSegment& segment, Real north_m, Real east_m);

/// Whether `next` goes on from where `previous` ends along the same line (the same course
/// and slope) or the same circle (centre, radius, sense, depth per turn): two pieces of one
/// longer segment, as a mission split for the survey range (docs/protocol.md). Within 1 cm
/// and 1e-4 rad. Precondition: both validate.
[[nodiscard]] bool continues(const PathSegment& previous, const PathSegment& next);

/// Continuous swept angle of an arc carried between queries, so that a multi-turn helix
/// is followed turn by turn (ignored for lines).
struct ArcHint {
  bool valid = false;     ///< false: no previous query on this segment
  Real swept_rad = R(0);  ///< previous swept angle from the start, >= 0 forward
};

struct SegmentQuery {
  NedPoint closest;                  ///< closest point of the supporting line / circle
  Real course_rad = R(0);            ///< alpha: path tangent at the closest point (eq. 43)
  Real along_track_m = R(0);         ///< progress s from the segment start; < 0 before it
  Real cross_track_m = R(0);         ///< e_y (eq. 43 form), > 0 to starboard of the path
  Real depth_desired_m = R(0);       ///< z_d(s), held at the end depths outside [0, length]
  Real depth_slope = R(0);           ///< dz_d/ds [m/m], 0 outside [0, length]
  Real vertical_track_m = R(0);      ///< e_z = z - z_d, > 0 below the path
  Real curvature_per_m = R(0);       ///< d(alpha)/ds: +1/R clockwise, -1/R counter-cw, 0 line
  Real progress_per_tangent = R(1);  ///< ds per metre moved along the tangent: R/rho on arcs
  Real swept_rad = R(0);             ///< arcs: continuous swept angle, feed back as ArcHint
  bool at_centre = false;            ///< arcs: too close to the centre, bearing held
};

/// Closest point, tangent, progress and errors of `position` against `segment`.
/// Precondition: validate(segment) == kOk.
[[nodiscard]] SegmentQuery query_segment(const PathSegment& segment, const NedPoint& position,
                                         const ArcHint& hint);

}  // namespace auv::core::inline AUV_CORE_VARIANT::guidance
