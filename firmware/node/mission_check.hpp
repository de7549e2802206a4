// The node's check of an uploaded mission (protocol/mission_wire.hpp): whether the vehicle
// can fly it, before it is stored. Every segment as the core's (lines, arcs, helices); then
// the joins, the turns, the slopes, the depths, the positions and the speed against the
// vehicle's limits. The first fault found is the answer, with the index of its segment.
//
// The limits (MissionLimits' defaults, NPS AUV II; docs/node.md "Missions"):
// - turns: radius >= 20 m, the steady turning radius at 15 deg of rudder (41.2 m across,
//   docs/vehicle-model.md), so that 5 deg are left for the current; and speed / radius <=
//   0.09 rad/s, under the heading reference's 0.1 rad/s rate limit (autopilot_config.cpp);
// - slopes: |dz/ds| <= tan 20 deg, the diving law's pitch command limit;
// - depths: 0.3 m (a hull below the surface) to the shallower of the mission's own limit
//   and the vehicle's 100 m;
// - positions: within +-1,000 km of the mission's origin, every coordinate of a segment
//   and an arc's extent: the cores see the mission through a window near the vehicle, in
//   coordinates from NAV_ORIGIN's grid point (mission_window.hpp, docs/protocol.md "Survey
//   range"); arcs of at most 5 km radius, so that a window's arc lies within its reach;
//   and at most 1,341 km in all, what TLM_GUIDANCE's progress counts;
// - joins: each segment starts within 0.5 m (3-D) of where the one before ends (both seen
//   from a point of the segment, so that float keeps its centimetres 1,000 km out);
// - corners, when the node rounds them: each leg longer than its corners' tangents.
#pragma once

#include <cstddef>
#include <cstdint>

#include "firmware/core/guidance/corner_rounding.hpp"
#include "firmware/core/guidance/guidance.hpp"
#include "firmware/core/guidance/path.hpp"
#include "firmware/core/guidance/path_segment.hpp"
#include "firmware/core/variant.hpp"
#include "firmware/protocol/messages.hpp"
#include "firmware/protocol/mission_wire.hpp"

namespace auv::node::inline AUV_CORE_VARIANT {

struct MissionLimits {
  core::Real min_speed_mps = core::R(0.5);
  core::Real max_speed_mps = core::R(2.5);
  core::Real min_radius_m = core::R(20.0);
  core::SmallReal max_turn_rate_rps = core::RS(0.09);  ///< SmallReal: 0.09 to 2e-10
  core::Real max_slope = core::R(0.364);               ///< tan(20 deg)
  core::Real min_depth_m = core::R(0.3);
  core::Real max_depth_m = core::R(100.0);
  core::Real join_tolerance_m = core::R(0.5);
  core::LargeReal max_position_m = core::RL(1'000'000.0);
  core::Real max_radius_m = core::R(5000.0);
  core::LargeReal max_length_m = core::RL(1'341'000.0);
  /// The node's corner radius (parameter 7), 0 = corners not rounded: each leg must hold
  /// the tangents of the corners at its ends (core/guidance/corner_rounding.hpp).
  core::Real corner_radius_m = core::R(0);
};

/// A line seen near one of its ends (`keep_end`: its end, else its start). In the fixed build
/// a line longer than kNearReachCm has its other end moved along it to that distance, so that
/// it converts to the core's Q15.16 (+-32 km) in a frame at the kept end, its direction and
/// slope kept to 1e-6 rad: what a corner at that end needs. The float build carries every
/// line whole: there, and for an arc, the segment as it is.
[[nodiscard]] protocol::mission::WireSegment near_end(const protocol::mission::WireSegment& s,
                                                      bool keep_end);
inline constexpr std::int64_t kNearReachCm = 1'000'000;  ///< 10 km

/// The tangent a corner takes from each of its legs: a rounded corner's own; for one that is
/// not rounded but within kTurnAmbiguityRad of the rounding's 1 deg, the tangent of a turn of
/// 1 deg + kTurnAmbiguityRad, since the window's pieces (points rounded to 1 mm, a direction
/// off by up to 1.4 mm over a piece's length) may tip it over and the core would round it;
/// else 0. The mission check and the window's split use it alike.
[[nodiscard]] core::Real corner_tangent_m(const core::guidance::Corner& c, core::Real radius_m);
inline constexpr double kTurnAmbiguityRad = 0.002;

/// A line's horizontal length [mm], rounded (integers: a 1,341 km line is beyond the fixed
/// core's Real).
[[nodiscard]] std::int64_t line_length_mm(const protocol::mission::WireSegment& s);

/// One wire segment as the core's. kOk, kDegenerate (no length, radius or sweep) or
/// kBadKind.
[[nodiscard]] protocol::mission::MissionResult to_segment(const protocol::mission::WireSegment& in,
                                                          core::guidance::PathSegment& out);
/// The same, relative to an origin [cm] (the survey range's window, mission_window.hpp).
[[nodiscard]] protocol::mission::MissionResult to_segment(const protocol::mission::WireSegment& in,
                                                          std::int64_t origin_north_cm,
                                                          std::int64_t origin_east_cm,
                                                          core::guidance::PathSegment& out);

/// to_segment about a point of the segment itself (a line's start, an arc's centre): whether
/// it converts, and its shape, wherever it lies (float keeps its cm 1,000 km out).
[[nodiscard]] protocol::mission::MissionResult to_local_segment(
    const protocol::mission::WireSegment& in, core::guidance::PathSegment& out);

/// kOk when the vehicle can fly mission within limits; else the first fault and its segment.
/// The same check for a mission decoded and for one read in place (a parsed view).
[[nodiscard]] protocol::mission::DecodeResult check_mission(
    const protocol::mission::WireMission& mission, const MissionLimits& limits);
[[nodiscard]] protocol::mission::DecodeResult check_mission(
    const protocol::mission::MissionView& mission, const MissionLimits& limits);

namespace detail {
template <std::size_t kCapacity, class SegmentAt>
bool to_path(std::size_t count, SegmentAt segment_at, core::guidance::Path<kCapacity>& path) {
  path.clear();
  for (std::size_t i = 0; i < count; ++i) {
    core::guidance::PathSegment segment;
    if (to_segment(segment_at(i), segment) != protocol::mission::MissionResult::kOk ||
        path.add(segment) != core::guidance::PathError::kOk) {
      path.clear();
      return false;
    }
  }
  return true;
}
}  // namespace detail

/// The mission's segments into path (emptied first). false, path left empty, when a segment
/// does not convert or does not fit; a mission that passed check_mission always converts.
template <std::size_t kCapacity>
[[nodiscard]] bool to_path(const protocol::mission::WireMission& mission,
                           core::guidance::Path<kCapacity>& path) {
  return detail::to_path(
      mission.count, [&mission](std::size_t i) { return mission.segments[i]; }, path);
}
template <std::size_t kCapacity>
[[nodiscard]] bool to_path(const protocol::mission::MissionView& mission,
                           core::guidance::Path<kCapacity>& path) {
  return detail::to_path(
      mission.count(), [&mission](std::size_t i) { return mission.segment(i); }, path);
}

}  // namespace auv::node::inline AUV_CORE_VARIANT
