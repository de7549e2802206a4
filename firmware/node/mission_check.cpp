// The node's mission check.
#include "firmware/node/mission_check.hpp"

#include <cmath>
#include <cstdint>

#include "firmware/core/fixed/q_math_kernels.hpp"
#include "firmware/core/guidance/corner_rounding.hpp"
#include "firmware/core/math.hpp"
#include "firmware/node/mission_window.hpp"
#include "firmware/node/node_real.hpp"
#include "firmware/protocol/integer_scaling.hpp"

namespace auv::node::inline AUV_CORE_VARIANT {

namespace g = core::guidance;
using protocol::mission::DecodeResult;
using protocol::mission::MissionResult;
using protocol::mission::SegmentKind;
using protocol::mission::WireMission;
using protocol::mission::WireSegment;

namespace {

constexpr core::Real kTwoPi = core::R(6.28318530718);
/// A run of legs the window cannot start inside (see check_any): 12 legs and 2 km, so that
/// a window holds two such runs and the pieces around them (32 pieces, 16 km of reach).
constexpr std::size_t kMaxUncutLegs = 12;
constexpr core::Real kMaxUncutM = core::R(2000.0);
/// What a leg must hold beyond its corners' tangents (the core's own check allows 1 mm).
#if defined(AUV_CORE_FIXED)
constexpr std::int64_t kCornerMarginMm = 10;
#else
constexpr float kCornerMargin = 0.01f;
#endif
/// A corner's tangent at most this: the window (24 km, 2 km pieces) must hold the pieces on
/// both sides of it and one more (a tangent of 10.5 km strands a flight: the window cannot
/// move on).
constexpr core::Real kMaxTangentM = core::R(5000.0);

/// How far a corner's tangent moves when the turn's direction is off by the rounding of the
/// window's pieces (dT/dtheta = (R^2 + T^2) / 2R, times 1e-4 rad in Q15.16, 1e-5 in float):
/// metres at a turn of 170 deg, millimetres below 90.
#if defined(AUV_CORE_FIXED)
std::int64_t tangent_sensitivity_mm(core::Real tangent_m, core::Real radius_m) {
  const std::int64_t t = to_mm(tangent_m);  // <= 5 km: the products below fit
  const std::int64_t r = to_mm(radius_m);   // 10 .. 200 m
  if (t == 0 || r <= 0) {
    return 0;
  }
  const std::int32_t per_rad = core::fixed::divide_rounded(r * r + t * t, 2 * r);
  return per_rad / 10'000;
}
#else
float tangent_sensitivity_m(float tangent_m, float radius_m) {
  if (!(tangent_m > 0.0f) || !(radius_m > 0.0f)) {
    return 0.0f;
  }
  return (radius_m * radius_m + tangent_m * tangent_m) / (2.0f * radius_m) * 1e-5f;
}
#endif

#if !defined(AUV_CORE_FIXED)
// The limits were float literals before they were Reals: the same floats.
static_assert(kTwoPi == 6.28318530718f && core::R(0.364) == 0.364f && core::R(0.09) == 0.09f &&
              core::R(0.3) == 0.3f && core::R(0.5) == 0.5f);
#endif

/// cm less an origin, in metres (float: exact below 2^24 cm, 167 km from the origin).
core::Real metres(std::int32_t cm, std::int64_t origin_cm = 0) {
  return from_cm(std::int64_t{cm} - origin_cm);
}

/// A bound in whole centimetres (the wire's 1,000 km).
std::int64_t whole_cm(core::LargeReal bound_m) {
#if defined(AUV_CORE_FIXED)
  return core::fixed::round_shift(std::int64_t{bound_m.raw()} * 100, bound_m.kFractionBits);
#else
  return protocol::scaled_steps(bound_m, 100);
#endif
}

bool within(std::int64_t cm, core::LargeReal bound_m) {
  const std::int64_t bound_cm = whole_cm(bound_m);
  return cm >= -bound_cm && cm <= bound_cm;
}

/// Every coordinate of the segment within the position bound; an arc with its extent.
bool positions_carried(const WireSegment& s, core::LargeReal bound_m) {
  if (s.kind == SegmentKind::kLine) {
    return within(s.north0_cm, bound_m) && within(s.east0_cm, bound_m) &&
           within(s.north1_cm, bound_m) && within(s.east1_cm, bound_m);
  }
  const std::int64_t r = s.radius_cm;
  return within(std::int64_t{s.centre_north_cm} - r, bound_m) &&
         within(std::int64_t{s.centre_north_cm} + r, bound_m) &&
         within(std::int64_t{s.centre_east_cm} - r, bound_m) &&
         within(std::int64_t{s.centre_east_cm} + r, bound_m);
}

struct Anchor {
  std::int64_t north_cm = 0;
  std::int64_t east_cm = 0;
};

/// A point of the segment: a line's start, an arc's centre.
Anchor anchor_of(const WireSegment& s) {
  return s.kind == SegmentKind::kLine ? Anchor{s.north0_cm, s.east0_cm}
                                      : Anchor{s.centre_north_cm, s.centre_east_cm};
}

core::Real distance_m(const g::NedPoint& a, const g::NedPoint& b) {
  const core::Real dn = a.north_m - b.north_m;
  const core::Real de = a.east_m - b.east_m;
  const core::Real dd = a.down_m - b.down_m;
#if defined(AUV_CORE_FIXED)
  return core::math::hypot(core::math::hypot(dn, de), dd);
#else
  return std::sqrt(dn * dn + de * de + dd * dd);
#endif
}

bool depth_ok(core::Real depth_m, core::Real deepest_m, const MissionLimits& limits) {
  return depth_m >= limits.min_depth_m && depth_m <= deepest_m;
}

/// The segment's (horizontal) length: the core's in the float build. In the fixed build a
/// line's from its integers (mm) and an arc's as R sweep in LargeReal: either may be beyond
/// the Real.
core::LargeReal segment_length(const WireSegment& s, const g::PathSegment& segment) {
#if defined(AUV_CORE_FIXED)
  if (s.kind == SegmentKind::kLine) {
    return from_mm<core::LargeReal>(line_length_mm(s));
  }
  return core::fixed::mul<core::LargeReal>(segment.arc.radius_m, segment.arc.sweep_rad);
#else
  (void)s;
  return g::segment_length_m(segment);
#endif
}

#if defined(AUV_CORE_FIXED)
/// The corner between a and b at their waypoint (a's end), in a frame there, each line seen
/// near it (near_end): a leg of any length, where the float build sees both from a's anchor.
g::Corner corner_at(const WireSegment& a, const WireSegment& b, core::Real radius_m) {
  if (a.kind != SegmentKind::kLine) {
    return {};
  }
  g::PathSegment before;
  g::PathSegment after;
  if (to_segment(near_end(a, true), a.north1_cm, a.east1_cm, before) != MissionResult::kOk ||
      to_segment(near_end(b, false), a.north1_cm, a.east1_cm, after) != MissionResult::kOk) {
    return {};
  }
  return g::corner_between(before, after, radius_m);
}
#endif

}  // namespace

WireSegment near_end(const WireSegment& s, bool keep_end) {
#if defined(AUV_CORE_FIXED)
  if (s.kind != SegmentKind::kLine) {
    return s;
  }
  const std::int64_t length_mm = line_length_mm(s);
  if (length_mm <= kNearReachCm * 10) {
    return s;
  }
  // The far end moved to kNearReachCm along the line: (far - kept) reach / length, rounded
  // once per coordinate (each product < 2^59, each quotient within the wire's int32).
  WireSegment out = s;
  const std::int32_t kept[3] = {keep_end ? s.north1_cm : s.north0_cm,
                                keep_end ? s.east1_cm : s.east0_cm,
                                keep_end ? s.down1_cm : s.down0_cm};
  const std::int32_t far[3] = {keep_end ? s.north0_cm : s.north1_cm,
                               keep_end ? s.east0_cm : s.east1_cm,
                               keep_end ? s.down0_cm : s.down1_cm};
  std::int32_t moved[3] = {};
  for (int k = 0; k < 3; ++k) {
    const std::int64_t d = std::int64_t{far[k]} - kept[k];
    moved[k] = kept[k] + core::fixed::divide_rounded(d * kNearReachCm * 10, length_mm);
  }
  std::int32_t& north = keep_end ? out.north0_cm : out.north1_cm;
  std::int32_t& east = keep_end ? out.east0_cm : out.east1_cm;
  std::int32_t& down = keep_end ? out.down0_cm : out.down1_cm;
  north = moved[0];
  east = moved[1];
  down = moved[2];
  return out;
#else
  (void)keep_end;
  return s;
#endif
}

core::Real corner_tangent_m(const g::Corner& c, core::Real radius_m) {
  if (c.rounded) {
    return c.tangent_m;
  }
  // Not rounded here, but within kTurnAmbiguityRad of the rounding's threshold: the window's
  // pieces (their points rounded to mm) may tip it over, and the core would round it.
  constexpr core::Real kThreshold = core::R(g::kMinRoundedTurnRad);
  constexpr core::Real kAmbiguity = core::R(kTurnAmbiguityRad);
  // tan((threshold + ambiguity) / 2), the widest turn it could be seen as.
  constexpr core::Real kTanHalf = core::R(0.0097270);
  const core::Real turn = core::math::abs(c.turn_rad);
  return radius_m > core::R(0) && turn > core::R(0) && !(turn < kThreshold - kAmbiguity)
             ? radius_m * kTanHalf
             : core::R(0);
}

std::int64_t line_length_mm(const WireSegment& s) {
  const std::int64_t dn = (std::int64_t{s.north1_cm} - s.north0_cm) * 10;
  const std::int64_t de = (std::int64_t{s.east1_cm} - s.east0_cm) * 10;
  // Contract: the positions were checked (positions_carried: within +-10^8 cm), so each
  // difference is below 2^31 mm and the sum of squares below 2^63 mm^2.
  return static_cast<std::int64_t>(core::fixed::detail::isqrt_rounded(
      static_cast<std::uint64_t>(dn * dn) + static_cast<std::uint64_t>(de * de)));
}

MissionResult to_segment(const WireSegment& in, g::PathSegment& out) {
  return to_segment(in, 0, 0, out);
}

MissionResult to_segment(const WireSegment& in, std::int64_t origin_north_cm,
                         std::int64_t origin_east_cm, g::PathSegment& out) {
  out = g::PathSegment{};
  switch (in.kind) {
    case SegmentKind::kLine:
      out.kind = g::SegmentKind::kLine;
      out.line.start = {metres(in.north0_cm, origin_north_cm), metres(in.east0_cm, origin_east_cm),
                        metres(in.down0_cm)};
      out.line.end = {metres(in.north1_cm, origin_north_cm), metres(in.east1_cm, origin_east_cm),
                      metres(in.down1_cm)};
      break;
    case SegmentKind::kArcClockwise:
    case SegmentKind::kArcCounterClockwise:
      out.kind = g::SegmentKind::kArc;
      out.arc.centre_north_m = metres(in.centre_north_cm, origin_north_cm);
      out.arc.centre_east_m = metres(in.centre_east_cm, origin_east_cm);
      out.arc.radius_m = from_cm(in.radius_cm);
      out.arc.start_bearing_rad = from_micro(in.start_bearing_urad);
      out.arc.sweep_rad = from_micro(in.sweep_urad);
      out.arc.direction = in.kind == SegmentKind::kArcClockwise
                              ? g::TurnDirection::kClockwise
                              : g::TurnDirection::kCounterClockwise;
      out.arc.start_depth_m = metres(in.start_down_cm);
      out.arc.depth_change_per_turn_m = metres(in.down_per_turn_cm);
      break;
    default:
      return MissionResult::kBadKind;
  }
  if (g::validate(out) != g::PathError::kOk || !(g::segment_length_m(out) >= core::R(0.1))) {
    return MissionResult::kDegenerate;
  }
  return MissionResult::kOk;
}

MissionResult to_local_segment(const WireSegment& in, g::PathSegment& out) {
  const Anchor anchor = anchor_of(in);
  return to_segment(in, anchor.north_cm, anchor.east_cm, out);
}

namespace {

/// A decoded mission seen as a view is.
struct DecodedSource {
  const WireMission& m;
  [[nodiscard]] std::uint8_t count() const { return m.count; }
  [[nodiscard]] std::uint16_t speed_mmps() const { return m.speed_mmps; }
  [[nodiscard]] std::uint16_t max_depth_cm() const { return m.max_depth_cm; }
  [[nodiscard]] WireSegment segment(std::size_t i) const { return m.segments[i]; }
};

template <class Mission>
DecodeResult check_any(const Mission& mission, const MissionLimits& limits) {
  using protocol::mission::kNoIndex;
  if (mission.count() == 0) {
    return {MissionResult::kNoSegments, kNoIndex};
  }
  if (mission.count() > protocol::mission::kMaxSegments ||
      mission.count() > core::guidance::kMaxPathSegments) {
    return {MissionResult::kTooManySegments, kNoIndex};
  }
  const core::Real speed_mps = from_mm(mission.speed_mmps());
  if (!(speed_mps >= limits.min_speed_mps && speed_mps <= limits.max_speed_mps)) {
    return {MissionResult::kBadSpeed, kNoIndex};
  }
  const core::Real mission_deepest_m = from_cm(mission.max_depth_cm());
  const core::Real deepest_m =
      mission_deepest_m < limits.max_depth_m ? mission_deepest_m : limits.max_depth_m;

  core::LargeReal total_m = core::RL(0);
  std::size_t uncut_legs = 0;  // consecutive legs without a straight part, joined by corners
  core::LargeReal uncut_m = core::RL(0);
  for (std::size_t i = 0; i < mission.count(); ++i) {
    const auto index = static_cast<std::uint8_t>(i);
    const WireSegment s = mission.segment(i);
    // Positions first: a coordinate beyond them may not even convert faithfully.
    if (!positions_carried(s, limits.max_position_m)) {
      return {MissionResult::kPositionOutOfRange, index};
    }
    // This segment and its neighbours seen from a point of it (float's centimetres hold a
    // few hundred km around it, not 1,000 km around the mission's origin).
    const Anchor anchor = anchor_of(s);
    g::PathSegment segment;
    if (const MissionResult r = to_segment(s, anchor.north_cm, anchor.east_cm, segment);
        r != MissionResult::kOk) {
      return {r, index};
    }
    g::PathSegment previous{};
    const bool has_previous =
        i > 0 && to_segment(mission.segment(i - 1), anchor.north_cm, anchor.east_cm, previous) ==
                     MissionResult::kOk;  // checked on its own turn
    const g::NedPoint start = g::segment_start(segment);
    const g::NedPoint end = g::segment_end(segment);
    if (has_previous && !(distance_m(g::segment_end(previous), start) <= limits.join_tolerance_m)) {
      return {MissionResult::kGap, index};
    }
    const core::LargeReal length_m = segment_length(s, segment);
    total_m += length_m;
    if (!(total_m <= limits.max_length_m)) {
      return {MissionResult::kPositionOutOfRange, index};
    }
    const core::Real climb_m = core::math::abs(end.down_m - start.down_m);
    if (!(core::LargeReal(climb_m) <=
          core::math::mul<core::LargeReal>(limits.max_slope, length_m))) {
      return {MissionResult::kTooSteep, index};
    }
    if (segment.kind == g::SegmentKind::kArc) {
      const core::Real radius_m = segment.arc.radius_m;
      if (!(radius_m <= limits.max_radius_m)) {
        return {MissionResult::kPositionOutOfRange, index};
      }
      if (!(radius_m >= limits.min_radius_m) ||
          !(speed_mps <= core::math::mul<core::Real>(limits.max_turn_rate_rps, radius_m))) {
        return {MissionResult::kTooTight, index};
      }
      // A helix's depth per turn against the turn's length (the same slope, said per turn).
      const core::Real per_turn_m = core::math::abs(segment.arc.depth_change_per_turn_m);
      if (!(per_turn_m <= limits.max_slope * kTwoPi * radius_m)) {
        return {MissionResult::kTooSteep, index};
      }
    }
    if (limits.corner_radius_m > core::R(0)) {
#if defined(AUV_CORE_FIXED)
      // Each corner in a frame at its waypoint (corner_at), as the window sees it; the next
      // segment only once its positions are known to fit the integers below.
      const g::Corner before = i > 0 && has_previous
                                   ? corner_at(mission.segment(i - 1), s, limits.corner_radius_m)
                                   : g::Corner{};
      const bool next_carried = i + 1 < mission.count() &&
                                positions_carried(mission.segment(i + 1), limits.max_position_m);
      const g::Corner after =
          next_carried ? corner_at(s, mission.segment(i + 1), limits.corner_radius_m) : g::Corner{};
#else
      g::PathSegment next{};
      const bool has_next =
          i + 1 < mission.count() && to_segment(mission.segment(i + 1), anchor.north_cm,
                                                anchor.east_cm, next) == MissionResult::kOk;
      const g::Corner before =
          has_previous ? g::corner_between(previous, segment, limits.corner_radius_m) : g::Corner{};
      const g::Corner after =
          has_next ? g::corner_between(segment, next, limits.corner_radius_m) : g::Corner{};
#endif
      const core::Real before_m = corner_tangent_m(before, limits.corner_radius_m);
      const core::Real after_m = corner_tangent_m(after, limits.corner_radius_m);
      // A corner whose tangent is beyond kMaxTangentM cannot be flown: no window holds the
      // pieces on both sides of it and the next (and the fixed build's Real would saturate).
      if (!(before_m <= kMaxTangentM) || !(after_m <= kMaxTangentM)) {
        return {MissionResult::kCornerTooTight, index};
      }
      // The leg holds its corners' tangents with a margin to spare: the core checks the same
      // (leg_holds_corners, 1 mm of slack) on the window's pieces, in its own frame and
      // rounding, and must never refuse what was accepted here. The margin: 1 cm, and per
      // corner how far its tangent moves for the directions' rounding (dT/dtheta eps).
#if defined(AUV_CORE_FIXED)
      const std::int64_t straight_mm = segment.kind == g::SegmentKind::kLine
                                           ? line_length_mm(s) - to_mm(before_m) - to_mm(after_m)
                                           : std::int64_t{0};
      const std::int64_t margin_mm = kCornerMarginMm +
                                     tangent_sensitivity_mm(before_m, limits.corner_radius_m) +
                                     tangent_sensitivity_mm(after_m, limits.corner_radius_m);
      if (segment.kind == g::SegmentKind::kLine && straight_mm < margin_mm) {
        return {MissionResult::kCornerTooTight, index};
      }
      // The window's rule for a leg it does not split (piece_count), on the same millimetres.
      const bool uncut = segment.kind == g::SegmentKind::kLine &&
                         straight_mm < to_mm(MissionWindow::kMinStraightM);
#else
      const float margin_m = kCornerMargin +
                             tangent_sensitivity_m(before_m, limits.corner_radius_m) +
                             tangent_sensitivity_m(after_m, limits.corner_radius_m);
      if (segment.kind == g::SegmentKind::kLine && !(before_m + after_m + margin_m <= length_m)) {
        return {MissionResult::kCornerTooTight, index};
      }
      const bool uncut =
          segment.kind == g::SegmentKind::kLine &&
          !(length_m - (before_m + after_m) >= core::LargeReal(MissionWindow::kMinStraightM));
#endif
      // A leg its corners leave no straight part of is not split (mission_window.hpp): no
      // window may start inside it. A run of them (joined by corners that are, or may be,
      // rounded) must leave a window room for two places to start at (32 pieces, within
      // reach): at most kMaxUncutLegs, kMaxUncutM long.
      if (!uncut || !(before_m > core::R(0))) {
        uncut_legs = 0;
        uncut_m = core::RL(0);
      }
      if (uncut) {
        ++uncut_legs;
        uncut_m += length_m;
        if (uncut_legs > kMaxUncutLegs || uncut_m > core::LargeReal(kMaxUncutM)) {
          return {MissionResult::kCornerTooTight, index};
        }
      }
    }
    // Depth is linear along every segment: its ends bound it.
    if (!depth_ok(start.down_m, deepest_m, limits) || !depth_ok(end.down_m, deepest_m, limits)) {
      return {MissionResult::kDepthOutOfRange, index};
    }
  }
  // Corners rounded add arcs, but the guidance never holds the whole mission: the window
  // gives it 32 pieces at a time (mission_window.hpp), so no count of them is refused.
  return {MissionResult::kOk, kNoIndex};
}

}  // namespace

DecodeResult check_mission(const WireMission& mission, const MissionLimits& limits) {
  return check_any(DecodedSource{mission}, limits);
}

DecodeResult check_mission(const protocol::mission::MissionView& mission,
                           const MissionLimits& limits) {
  return check_any(mission, limits);
}

}  // namespace auv::node::inline AUV_CORE_VARIANT
