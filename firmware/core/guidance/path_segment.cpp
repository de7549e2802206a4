// Path primitives: construction, validation and the closest-point query (eq. 43).
#include "firmware/core/guidance/path_segment.hpp"

#include "firmware/core/math.hpp"

namespace auv::core::inline AUV_CORE_VARIANT::guidance {

namespace m = auv::core::math;

namespace {

/// Below this fraction of the radius the bearing from the centre is meaningless.
constexpr Real kCentreFraction = R(1e-3);
/// R / rho is capped at 1 / this fraction: progress rate stays finite near the centre.
constexpr Real kProgressRhoFloorFraction = R(0.1);

bool finite(const NedPoint& p) {
  return m::is_finite(p.north_m) && m::is_finite(p.east_m) && m::is_finite(p.down_m);
}

/// +1 for a clockwise arc (bearing grows), -1 for counter-clockwise.
Real turn_sign(TurnDirection direction) {
  switch (direction) {
    case TurnDirection::kClockwise:
      return R(1);
    case TurnDirection::kCounterClockwise:
      return R(-1);
  }
  return R(1);
}

bool valid_direction(TurnDirection direction) {
  switch (direction) {
    case TurnDirection::kClockwise:
    case TurnDirection::kCounterClockwise:
      return true;
  }
  return false;
}

Real line_length_m(const LineGeometry& line) {
  // hypot: a 150 m leg squared would overflow the fixed-point Real (float: the same sum).
  return m::hypot(line.end.north_m - line.start.north_m, line.end.east_m - line.start.east_m);
}

/// dz/ds of a helix [m/m]: depth change per turn over the horizontal length of a turn.
Real arc_depth_slope(const ArcGeometry& arc) {
  return arc.depth_change_per_turn_m / (m::kTwoPi * arc.radius_m);
}

PathError validate_line(const LineGeometry& line) {
  if (!finite(line.start) || !finite(line.end)) {
    return PathError::kNotFinite;
  }
  // A purely vertical leg has no horizontal direction to steer along.
  if (!(line_length_m(line) > R(1e-3))) {
    return PathError::kZeroLength;
  }
  return PathError::kOk;
}

PathError validate_arc(const ArcGeometry& arc) {
  if (!m::is_finite(arc.centre_north_m) || !m::is_finite(arc.centre_east_m) ||
      !m::is_finite(arc.radius_m) || !m::is_finite(arc.start_bearing_rad) ||
      !m::is_finite(arc.sweep_rad) || !m::is_finite(arc.start_depth_m) ||
      !m::is_finite(arc.depth_change_per_turn_m)) {
    return PathError::kNotFinite;
  }
  if (!(arc.radius_m > R(1e-3))) {
    return PathError::kZeroRadius;
  }
  if (!(arc.sweep_rad > R(1e-6))) {
    return PathError::kBadSweep;
  }
  if (!valid_direction(arc.direction)) {
    return PathError::kBadDirection;
  }
  return PathError::kOk;
}

SegmentQuery query_line(const LineGeometry& line, const NedPoint& p) {
  SegmentQuery q;
  const Real dn = line.end.north_m - line.start.north_m;
  const Real de = line.end.east_m - line.start.east_m;
  const Real length_m = m::hypot(dn, de);
  const Real cos_a = dn / length_m;
  const Real sin_a = de / length_m;
  const Real rel_n = p.north_m - line.start.north_m;
  const Real rel_e = p.east_m - line.start.east_m;

  q.course_rad = m::wrap_pi(m::atan2(de, dn));       // eq. 43, atan2 may give -pi
  q.along_track_m = rel_n * cos_a + rel_e * sin_a;   // projection on the tangent
  q.cross_track_m = -rel_n * sin_a + rel_e * cos_a;  // eq. 43 form
  q.closest.north_m = line.start.north_m + q.along_track_m * cos_a;
  q.closest.east_m = line.start.east_m + q.along_track_m * sin_a;

  const Real slope = (line.end.down_m - line.start.down_m) / length_m;
  const bool inside = q.along_track_m > R(0) && q.along_track_m < length_m;
  q.depth_desired_m = line.start.down_m + slope * m::clamp(q.along_track_m, R(0), length_m);
  q.depth_slope = inside ? slope : R(0);
  q.closest.down_m = q.depth_desired_m;
  q.vertical_track_m = p.down_m - q.depth_desired_m;
  q.curvature_per_m = R(0);
  q.progress_per_tangent = R(1);
  return q;
}

SegmentQuery query_arc(const ArcGeometry& arc, const NedPoint& p, const ArcHint& hint) {
  SegmentQuery q;
  const Real dir = turn_sign(arc.direction);
  const Real rel_n = p.north_m - arc.centre_north_m;
  const Real rel_e = p.east_m - arc.centre_east_m;
  const Real rho_m = m::hypot(rel_n, rel_e);

  Real cos_phi = R(1);
  Real sin_phi = R(0);
  if (rho_m > kCentreFraction * arc.radius_m) {
    cos_phi = rel_n / rho_m;
    sin_phi = rel_e / rho_m;
    // Swept angle relative to the start, in the direction of travel. With a previous
    // value, unwrap from it (the step is kept in (-pi, pi]) so that the query stays on
    // the current turn of a helix; without one, take the branch nearest the start.
    const Real measured = dir * (m::atan2(rel_e, rel_n) - arc.start_bearing_rad);
    q.swept_rad =
        hint.valid ? hint.swept_rad + m::wrap_pi(measured - hint.swept_rad) : m::wrap_pi(measured);
  } else {
    // At the centre every bearing is equally close: hold the previous one.
    q.at_centre = true;
    q.swept_rad = hint.valid ? hint.swept_rad : R(0);
    const Real phi = arc.start_bearing_rad + dir * q.swept_rad;
    cos_phi = m::cos(phi);
    sin_phi = m::sin(phi);
  }

  q.closest.north_m = arc.centre_north_m + arc.radius_m * cos_phi;
  q.closest.east_m = arc.centre_east_m + arc.radius_m * sin_phi;

  // Tangent at the closest point: d/d(phi) of (cos, sin) is (-sin, cos), times the sense.
  const Real tan_n = -dir * sin_phi;
  const Real tan_e = dir * cos_phi;
  q.course_rad = m::wrap_pi(m::atan2(tan_e, tan_n));
  q.cross_track_m =
      -(p.north_m - q.closest.north_m) * tan_e + (p.east_m - q.closest.east_m) * tan_n;

  const Real length_m = arc.radius_m * arc.sweep_rad;
  q.along_track_m = arc.radius_m * q.swept_rad;
  const Real slope = arc_depth_slope(arc);
  const bool inside = q.along_track_m > R(0) && q.along_track_m < length_m;
  q.depth_desired_m = arc.start_depth_m + slope * m::clamp(q.along_track_m, R(0), length_m);
  q.depth_slope = inside ? slope : R(0);
  q.closest.down_m = q.depth_desired_m;
  q.vertical_track_m = p.down_m - q.depth_desired_m;
  q.curvature_per_m = dir / arc.radius_m;
  // The closest point moves R / rho times as fast as the vehicle's tangential motion.
  q.progress_per_tangent = arc.radius_m / m::max(rho_m, kProgressRhoFloorFraction * arc.radius_m);
  return q;
}

}  // namespace

SegmentResult make_line(const NedPoint& start, const NedPoint& end) {
  SegmentResult result;
  result.segment.kind = SegmentKind::kLine;
  result.segment.line.start = start;
  result.segment.line.end = end;
  result.error = validate(result.segment);
  return result;
}

SegmentResult make_arc(const ArcSpec& spec) {
  SegmentResult result;
  result.segment.kind = SegmentKind::kArc;
  ArcGeometry& arc = result.segment.arc;
  arc.centre_north_m = spec.centre_north_m;
  arc.centre_east_m = spec.centre_east_m;
  arc.radius_m = spec.radius_m;
  arc.start_bearing_rad = m::wrap_pi(spec.start_bearing_rad);
  arc.sweep_rad = spec.sweep_rad;
  arc.direction = spec.direction;
  arc.start_depth_m = spec.depth_m;
  arc.depth_change_per_turn_m = R(0);
  result.error = validate(result.segment);
  return result;
}

SegmentResult make_helix(const HelixSpec& spec) {
  SegmentResult result;
  result.segment.kind = SegmentKind::kArc;
  ArcGeometry& arc = result.segment.arc;
  arc.centre_north_m = spec.centre_north_m;
  arc.centre_east_m = spec.centre_east_m;
  arc.radius_m = spec.radius_m;
  arc.start_bearing_rad = m::wrap_pi(spec.start_bearing_rad);
  arc.sweep_rad = spec.turns * m::kTwoPi;
  arc.direction = spec.direction;
  arc.start_depth_m = spec.start_depth_m;
  arc.depth_change_per_turn_m = spec.depth_change_per_turn_m;
  result.error = validate(result.segment);
  return result;
}

PathError validate(const PathSegment& segment) {
  switch (segment.kind) {
    case SegmentKind::kLine:
      return validate_line(segment.line);
    case SegmentKind::kArc:
      return validate_arc(segment.arc);
  }
  return PathError::kBadKind;
}

Real segment_length_m(const PathSegment& segment) {
  switch (segment.kind) {
    case SegmentKind::kLine:
      return line_length_m(segment.line);
    case SegmentKind::kArc:
      return segment.arc.radius_m * segment.arc.sweep_rad;
  }
  return R(0);
}

NedPoint segment_start(const PathSegment& segment) {
  switch (segment.kind) {
    case SegmentKind::kLine:
      return segment.line.start;
    case SegmentKind::kArc: {
      const ArcGeometry& arc = segment.arc;
      return NedPoint{arc.centre_north_m + arc.radius_m * m::cos(arc.start_bearing_rad),
                      arc.centre_east_m + arc.radius_m * m::sin(arc.start_bearing_rad),
                      arc.start_depth_m};
    }
  }
  return NedPoint{};
}

NedPoint segment_end(const PathSegment& segment) {
  switch (segment.kind) {
    case SegmentKind::kLine:
      return segment.line.end;
    case SegmentKind::kArc: {
      const ArcGeometry& arc = segment.arc;
      const Real bearing = arc.start_bearing_rad + turn_sign(arc.direction) * arc.sweep_rad;
      return NedPoint{arc.centre_north_m + arc.radius_m * m::cos(bearing),
                      arc.centre_east_m + arc.radius_m * m::sin(bearing),
                      arc.start_depth_m + arc_depth_slope(arc) * segment_length_m(segment)};
    }
  }
  return NedPoint{};
}

void translate(PathSegment& segment, Real north_m, Real east_m) {
  segment.line.start.north_m -= north_m;
  segment.line.start.east_m -= east_m;
  segment.line.end.north_m -= north_m;
  segment.line.end.east_m -= east_m;
  segment.arc.centre_north_m -= north_m;
  segment.arc.centre_east_m -= east_m;
}

namespace {

constexpr Real kContinuityM = R(0.01);
constexpr Real kContinuityRad = R(1e-4);

bool near(Real a, Real b, Real tolerance) {
  return m::abs(a - b) <= tolerance;
}

bool lines_continue(const LineGeometry& a, const LineGeometry& b) {
  if (!near(a.end.north_m, b.start.north_m, kContinuityM) ||
      !near(a.end.east_m, b.start.east_m, kContinuityM) ||
      !near(a.end.down_m, b.start.down_m, kContinuityM)) {
    return false;
  }
  // Unit directions: the products of two kilometre legs would overflow the fixed-point Real.
  const Real length_a = line_length_m(a);
  const Real length_b = line_length_m(b);
  const Real na = (a.end.north_m - a.start.north_m) / length_a;
  const Real ea = (a.end.east_m - a.start.east_m) / length_a;
  const Real nb = (b.end.north_m - b.start.north_m) / length_b;
  const Real eb = (b.end.east_m - b.start.east_m) / length_b;
  const Real slope_a = (a.end.down_m - a.start.down_m) / length_a;
  const Real slope_b = (b.end.down_m - b.start.down_m) / length_b;
  return near(na * eb - ea * nb, R(0), kContinuityRad) && na * nb + ea * eb > R(0) &&
         near(slope_a, slope_b, kContinuityRad);
}

bool arcs_continue(const PathSegment& a, const PathSegment& b) {
  const ArcGeometry& x = a.arc;
  const ArcGeometry& y = b.arc;
  if (x.direction != y.direction || !near(x.centre_north_m, y.centre_north_m, kContinuityM) ||
      !near(x.centre_east_m, y.centre_east_m, kContinuityM) ||
      !near(x.radius_m, y.radius_m, kContinuityM) ||
      !near(arc_depth_slope(x), arc_depth_slope(y), kContinuityRad)) {
    return false;
  }
  const Real end_bearing = x.start_bearing_rad + turn_sign(x.direction) * x.sweep_rad;
  return near(m::wrap_pi(y.start_bearing_rad - end_bearing), R(0), kContinuityRad) &&
         near(segment_end(a).down_m, y.start_depth_m, kContinuityM);
}

}  // namespace

bool continues(const PathSegment& previous, const PathSegment& next) {
  if (previous.kind != next.kind) {
    return false;
  }
  return previous.kind == SegmentKind::kLine ? lines_continue(previous.line, next.line)
                                             : arcs_continue(previous, next);
}

SegmentQuery query_segment(const PathSegment& segment, const NedPoint& position,
                           const ArcHint& hint) {
  switch (segment.kind) {
    case SegmentKind::kLine:
      return query_line(segment.line, position);
    case SegmentKind::kArc:
      return query_arc(segment.arc, position, hint);
  }
  return SegmentQuery{};
}

}  // namespace auv::core::inline AUV_CORE_VARIANT::guidance
