// Circular arcs: closest point, tangent at it, signed radial cross-track, progress.
#include <CppUTest/TestHarness.h>

#include <cmath>

#include "firmware/core/guidance/path_segment.hpp"

using auv::core::R;
using namespace auv::core::guidance;

namespace {

constexpr double kTol = 1e-4;
constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

/// Point at `bearing_deg` and distance `rho` from (cn, ce).
NedPoint polar(double cn, double ce, double rho, double bearing_deg, double down = 0.0) {
  return NedPoint{R(cn + rho * std::cos(bearing_deg * kDeg)),
                  R(ce + rho * std::sin(bearing_deg * kDeg)), R(down)};
}

PathSegment clockwise_arc() {
  // Centre (10, 20), radius 30, from bearing 0 (the point (40, 20)) a quarter turn right.
  ArcSpec spec;
  spec.centre_north_m = R(10);
  spec.centre_east_m = R(20);
  spec.radius_m = R(30);
  spec.start_bearing_rad = R(0);
  spec.sweep_rad = R(kPi / 2);
  spec.direction = TurnDirection::kClockwise;
  spec.depth_m = R(5);
  const SegmentResult result = make_arc(spec);
  CHECK(result.error == PathError::kOk);
  return result.segment;
}

PathSegment counter_clockwise_arc() {
  // Centre (0, 0), radius 20, from bearing 0 (the point (20, 0)) half a turn left.
  ArcSpec spec;
  spec.radius_m = R(20);
  spec.sweep_rad = R(kPi);
  spec.direction = TurnDirection::kCounterClockwise;
  spec.depth_m = R(3);
  const SegmentResult result = make_arc(spec);
  CHECK(result.error == PathError::kOk);
  return result.segment;
}

}  // namespace

TEST_GROUP(PathArc){};

TEST(PathArc, ClockwiseArcStartsEastboundAtItsNorthPoint) {
  const PathSegment seg = clockwise_arc();
  const SegmentQuery q = query_segment(seg, polar(10, 20, 30, 0), ArcHint{});
  DOUBLES_EQUAL(kPi / 2, q.course_rad, kTol);  // a right turn at the top goes east
  DOUBLES_EQUAL(0.0, q.along_track_m, kTol);
  DOUBLES_EQUAL(0.0, q.cross_track_m, kTol);
  DOUBLES_EQUAL(40.0, segment_start(seg).north_m, kTol);
  DOUBLES_EQUAL(20.0, segment_start(seg).east_m, kTol);
  DOUBLES_EQUAL(10.0, segment_end(seg).north_m, kTol);  // bearing 90: (10, 50)
  DOUBLES_EQUAL(50.0, segment_end(seg).east_m, kTol);
  DOUBLES_EQUAL(30 * kPi / 2, segment_length_m(seg), kTol);
}

TEST(PathArc, InsideARightTurnIsStarboard) {
  const PathSegment seg = clockwise_arc();
  const SegmentQuery q = query_segment(seg, polar(10, 20, 25, 45, 7), ArcHint{});
  DOUBLES_EQUAL(10 + 30 * std::cos(45 * kDeg), q.closest.north_m, kTol);
  DOUBLES_EQUAL(20 + 30 * std::sin(45 * kDeg), q.closest.east_m, kTol);
  DOUBLES_EQUAL(135 * kDeg, q.course_rad, kTol);  // tangent at the closest point
  DOUBLES_EQUAL(+5.0, q.cross_track_m, kTol);     // centre side of a right turn
  DOUBLES_EQUAL(30 * kPi / 4, q.along_track_m, kTol);
  DOUBLES_EQUAL(5.0, q.depth_desired_m, kTol);
  DOUBLES_EQUAL(0.0, q.depth_slope, 0.0);
  DOUBLES_EQUAL(2.0, q.vertical_track_m, kTol);
  DOUBLES_EQUAL(1.0 / 30, q.curvature_per_m, 1e-6);
  DOUBLES_EQUAL(30.0 / 25.0, q.progress_per_tangent, 1e-5);
}

TEST(PathArc, OutsideARightTurnIsPort) {
  const PathSegment seg = clockwise_arc();
  const SegmentQuery q = query_segment(seg, polar(10, 20, 35, 45), ArcHint{});
  DOUBLES_EQUAL(-5.0, q.cross_track_m, kTol);
  DOUBLES_EQUAL(135 * kDeg, q.course_rad, kTol);
}

TEST(PathArc, CounterClockwiseArcTangentCrossTrackAndProgress) {
  const PathSegment seg = counter_clockwise_arc();
  // At the west point of a left turn from the north point the path heads south.
  const SegmentQuery inside = query_segment(seg, polar(0, 0, 18, -90), ArcHint{});
  DOUBLES_EQUAL(kPi, inside.course_rad, kTol);
  DOUBLES_EQUAL(-2.0, inside.cross_track_m, kTol);  // centre side of a left turn: port
  DOUBLES_EQUAL(20 * kPi / 2, inside.along_track_m, kTol);
  DOUBLES_EQUAL(-1.0 / 20, inside.curvature_per_m, 1e-6);
  const SegmentQuery outside = query_segment(seg, polar(0, 0, 23, -90), ArcHint{});
  DOUBLES_EQUAL(+3.0, outside.cross_track_m, kTol);
  // Start heading of a left turn at the north point is west.
  DOUBLES_EQUAL(-kPi / 2, query_segment(seg, polar(0, 0, 20, 0), ArcHint{}).course_rad, kTol);
}

TEST(PathArc, PointBeforeTheStartHasNegativeProgress) {
  const PathSegment seg = clockwise_arc();
  const SegmentQuery q = query_segment(seg, polar(10, 20, 30, -10), ArcHint{});
  DOUBLES_EQUAL(-30 * 10 * kDeg, q.along_track_m, kTol);
}

TEST(PathArc, AtTheCentreTheBearingIsHeldFromThePreviousQuery) {
  const PathSegment seg = clockwise_arc();
  ArcHint hint;
  hint.valid = true;
  hint.swept_rad = R(30 * kDeg);
  const SegmentQuery q = query_segment(seg, NedPoint{R(10), R(20), R(0)}, hint);
  CHECK(q.at_centre);
  DOUBLES_EQUAL(30 * kDeg, q.swept_rad, 1e-6);
  DOUBLES_EQUAL(120 * kDeg, q.course_rad, kTol);
  DOUBLES_EQUAL(30.0, q.cross_track_m, kTol);  // the whole radius, on the centre side
}

TEST(PathArc, ZeroRadiusOrSweepIsRefused) {
  ArcSpec spec;
  spec.radius_m = R(0);
  spec.sweep_rad = R(1);
  CHECK(make_arc(spec).error == PathError::kZeroRadius);
  spec.radius_m = R(-3);
  CHECK(make_arc(spec).error == PathError::kZeroRadius);
  spec.radius_m = R(10);
  spec.sweep_rad = R(0);
  CHECK(make_arc(spec).error == PathError::kBadSweep);
  spec.sweep_rad = R(-1);
  CHECK(make_arc(spec).error == PathError::kBadSweep);
  spec.sweep_rad = R(1);
  CHECK(make_arc(spec).error == PathError::kOk);
}
