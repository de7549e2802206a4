// Corner rounding.
#include "firmware/core/guidance/corner_rounding.hpp"

#include "firmware/core/math.hpp"

namespace auv::core::inline AUV_CORE_VARIANT::guidance {

namespace m = math;

namespace {

struct Leg {
  Real north = R(0), east = R(0);  ///< unit horizontal direction
  Real length_m = R(0);
};

Leg leg_of(const PathSegment& s) {
  const Real dn = s.line.end.north_m - s.line.start.north_m;
  const Real de = s.line.end.east_m - s.line.start.east_m;
  Leg leg;
  leg.length_m = m::hypot(dn, de);
  if (leg.length_m > R(0)) {
    leg.north = dn / leg.length_m;
    leg.east = de / leg.length_m;
  }
  return leg;
}

/// Depth on line s at horizontal distance d from its start.
Real depth_at(const PathSegment& s, Real d, Real length_m) {
  return s.line.start.down_m + (s.line.end.down_m - s.line.start.down_m) * (d / length_m);
}

}  // namespace

Corner corner_between(const PathSegment& a, const PathSegment& b, Real radius_m) {
  Corner c;
  if (a.kind != SegmentKind::kLine || b.kind != SegmentKind::kLine || !(radius_m > R(0))) {
    return c;
  }
  const Leg la = leg_of(a);
  const Leg lb = leg_of(b);
  if (!(la.length_m > R(0)) || !(lb.length_m > R(0))) {
    return c;
  }
  c.turn_rad = m::wrap_pi(m::atan2(lb.east, lb.north) - m::atan2(la.east, la.north));
  const Real half = m::abs(c.turn_rad) / R(2);
  if (!(m::abs(c.turn_rad) >= R(kMinRoundedTurnRad))) {
    return c;
  }
  c.rounded = true;
  c.tangent_m = radius_m * m::sin(half) / m::cos(half);
  return c;
}

CornerArc corner_arc(const PathSegment& a, const PathSegment& b, Real radius_m) {
  const Corner c = corner_between(a, b, radius_m);
  const Leg la = leg_of(a);
  const Leg lb = leg_of(b);
  const NedPoint& waypoint = a.line.end;
  CornerArc out;
  out.start = {waypoint.north_m - c.tangent_m * la.north, waypoint.east_m - c.tangent_m * la.east,
               depth_at(a, la.length_m - c.tangent_m, la.length_m)};
  out.end = {waypoint.north_m + c.tangent_m * lb.north, waypoint.east_m + c.tangent_m * lb.east,
             depth_at(b, c.tangent_m, lb.length_m)};
  // The centre lies R to the inside of the turn: starboard of the first leg for a turn to
  // starboard, (-east, north) being the leg's starboard normal.
  const bool starboard = c.turn_rad > R(0);
  const Real side = starboard ? R(1) : R(-1);
  ArcGeometry& arc = out.arc.arc;
  out.arc.kind = SegmentKind::kArc;
  arc.centre_north_m = out.start.north_m - side * radius_m * la.east;
  arc.centre_east_m = out.start.east_m + side * radius_m * la.north;
  arc.radius_m = radius_m;
  arc.start_bearing_rad =
      m::atan2(out.start.east_m - arc.centre_east_m, out.start.north_m - arc.centre_north_m);
  arc.sweep_rad = m::abs(c.turn_rad);
  arc.direction = starboard ? TurnDirection::kClockwise : TurnDirection::kCounterClockwise;
  arc.start_depth_m = out.start.down_m;
  arc.depth_change_per_turn_m = (out.end.down_m - out.start.down_m) * (m::kTwoPi / arc.sweep_rad);
  return out;
}

bool leg_holds_corners(const PathSegment* before, const PathSegment& leg, const PathSegment* after,
                       Real radius_m) {
  if (leg.kind != SegmentKind::kLine) {
    return true;
  }
  Real used = R(0);
  if (before != nullptr) {
    const Corner c = corner_between(*before, leg, radius_m);
    used = used + (c.rounded ? c.tangent_m : R(0));
  }
  if (after != nullptr) {
    const Corner c = corner_between(leg, *after, radius_m);
    used = used + (c.rounded ? c.tangent_m : R(0));
  }
  return used <= leg_of(leg).length_m + R(0.001);
}

std::size_t rounded_corners(std::span<const PathSegment> in, Real radius_m) {
  std::size_t arcs = 0;
  for (std::size_t i = 1; i < in.size(); ++i) {
    arcs += corner_between(in[i - 1], in[i], radius_m).rounded ? 1u : 0u;
  }
  return arcs;
}

CornerResult check_corners(std::span<const PathSegment> in, Real radius_m) {
  for (std::size_t i = 0; i < in.size(); ++i) {
    const PathSegment* before = i > 0 ? &in[i - 1] : nullptr;
    const PathSegment* after = i + 1 < in.size() ? &in[i + 1] : nullptr;
    if (!leg_holds_corners(before, in[i], after, radius_m)) {
      return {CornerError::kLegTooShort, i};
    }
  }
  return {};
}

}  // namespace auv::core::inline AUV_CORE_VARIANT::guidance
