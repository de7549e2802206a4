// The node's mission check.
#include "firmware/node/mission_check.hpp"

#include <cmath>
#include <cstdint>

#include "firmware/core/guidance/corner_rounding.hpp"
#include "firmware/node/mission_window.hpp"
#include "firmware/protocol/integer_scaling.hpp"

namespace auv::node::inline AUV_CORE_VARIANT {

namespace g = core::guidance;
using protocol::mission::DecodeResult;
using protocol::mission::MissionResult;
using protocol::mission::SegmentKind;
using protocol::mission::WireMission;
using protocol::mission::WireSegment;

namespace {

constexpr float kTwoPi = 6.28318530718f;
/// A run of legs the window cannot start inside (see check_any): 12 legs and 2 km, so that
/// a window holds two such runs and the pieces around them (32 pieces, 16 km of reach).
constexpr std::size_t kMaxUncutLegs = 12;
constexpr float kMaxUncutM = 2000.0f;

/// cm less an origin, in metres (exact below 2^24 cm, 167 km from the origin).
float metres(std::int32_t cm, std::int64_t origin_cm = 0) {
  return static_cast<float>(std::int64_t{cm} - origin_cm) * 0.01f;
}

bool within(std::int64_t cm, float bound_m) {
  // The bound is whole centimetres (the wire's 1,000 km), where rounding is truncation.
  const std::int64_t bound_cm = protocol::scaled_steps(bound_m, 100);
  return cm >= -bound_cm && cm <= bound_cm;
}

/// Every coordinate of the segment within the position bound; an arc with its extent.
bool positions_carried(const WireSegment& s, float bound_m) {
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

float distance_m(const g::NedPoint& a, const g::NedPoint& b) {
  const float dn = static_cast<float>(a.north_m - b.north_m);
  const float de = static_cast<float>(a.east_m - b.east_m);
  const float dd = static_cast<float>(a.down_m - b.down_m);
  return std::sqrt(dn * dn + de * de + dd * dd);
}

bool depth_ok(float depth_m, float deepest_m, const MissionLimits& limits) {
  return depth_m >= limits.min_depth_m && depth_m <= deepest_m;
}

}  // namespace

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
      out.arc.radius_m = static_cast<float>(in.radius_cm) * 0.01f;
      out.arc.start_bearing_rad = static_cast<float>(in.start_bearing_urad) * 1e-6f;
      out.arc.sweep_rad = static_cast<float>(in.sweep_urad) * 1e-6f;
      out.arc.direction = in.kind == SegmentKind::kArcClockwise
                              ? g::TurnDirection::kClockwise
                              : g::TurnDirection::kCounterClockwise;
      out.arc.start_depth_m = metres(in.start_down_cm);
      out.arc.depth_change_per_turn_m = metres(in.down_per_turn_cm);
      break;
    default:
      return MissionResult::kBadKind;
  }
  if (g::validate(out) != g::PathError::kOk || !(g::segment_length_m(out) >= 0.1f)) {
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
  const float speed_mps = static_cast<float>(mission.speed_mmps()) * 0.001f;
  if (!(speed_mps >= limits.min_speed_mps && speed_mps <= limits.max_speed_mps)) {
    return {MissionResult::kBadSpeed, kNoIndex};
  }
  const float mission_deepest_m = static_cast<float>(mission.max_depth_cm()) * 0.01f;
  const float deepest_m =
      mission_deepest_m < limits.max_depth_m ? mission_deepest_m : limits.max_depth_m;

  float total_m = 0.0f;
  std::size_t uncut_legs = 0;  // consecutive legs without a straight part, joined by corners
  float uncut_m = 0.0f;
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
    const float length_m = static_cast<float>(g::segment_length_m(segment));
    total_m += length_m;
    if (!(total_m <= limits.max_length_m)) {
      return {MissionResult::kPositionOutOfRange, index};
    }
    const float climb_m = std::fabs(static_cast<float>(end.down_m - start.down_m));
    if (!(climb_m <= limits.max_slope * length_m)) {
      return {MissionResult::kTooSteep, index};
    }
    if (segment.kind == g::SegmentKind::kArc) {
      const float radius_m = static_cast<float>(segment.arc.radius_m);
      if (!(radius_m <= limits.max_radius_m)) {
        return {MissionResult::kPositionOutOfRange, index};
      }
      if (!(radius_m >= limits.min_radius_m) ||
          !(speed_mps <= limits.max_turn_rate_rps * radius_m)) {
        return {MissionResult::kTooTight, index};
      }
      // A helix's depth per turn against the turn's length (the same slope, said per turn).
      const float per_turn_m = std::fabs(static_cast<float>(segment.arc.depth_change_per_turn_m));
      if (!(per_turn_m <= limits.max_slope * kTwoPi * radius_m)) {
        return {MissionResult::kTooSteep, index};
      }
    }
    if (limits.corner_radius_m > 0.0f) {
      g::PathSegment next{};
      const bool has_next =
          i + 1 < mission.count() && to_segment(mission.segment(i + 1), anchor.north_cm,
                                                anchor.east_cm, next) == MissionResult::kOk;
      if (!g::leg_holds_corners(has_previous ? &previous : nullptr, segment,
                                has_next ? &next : nullptr, limits.corner_radius_m)) {
        return {MissionResult::kCornerTooTight, index};
      }
      // A leg its corners leave no straight part of is not split (mission_window.hpp): no
      // window may start inside it. A run of them must leave a window room for two places
      // to start at (32 pieces, within reach): at most kMaxUncutLegs, kMaxUncutM long.
      const g::Corner before =
          has_previous ? g::corner_between(previous, segment, limits.corner_radius_m) : g::Corner{};
      const g::Corner after =
          has_next ? g::corner_between(segment, next, limits.corner_radius_m) : g::Corner{};
      const bool uncut = segment.kind == g::SegmentKind::kLine &&
                         !(length_m - static_cast<float>(before.tangent_m + after.tangent_m) >=
                           MissionWindow::kMinStraightM);
      if (!uncut || !before.rounded) {
        uncut_legs = 0;
        uncut_m = 0.0f;
      }
      if (uncut) {
        ++uncut_legs;
        uncut_m += length_m;
        if (uncut_legs > kMaxUncutLegs || uncut_m > kMaxUncutM) {
          return {MissionResult::kCornerTooTight, index};
        }
      }
    }
    // Depth is linear along every segment: its ends bound it.
    if (!depth_ok(static_cast<float>(start.down_m), deepest_m, limits) ||
        !depth_ok(static_cast<float>(end.down_m), deepest_m, limits)) {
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
