// Straight segments: course, progress, signed cross-track, depth and errors (eq. 43).
#include <CppUTest/TestHarness.h>

#include <cmath>

#include "firmware/core/guidance/path_segment.hpp"

using auv::core::R;
using namespace auv::core::guidance;

namespace {

constexpr double kTol = 1e-4;
constexpr double kPi = 3.14159265358979323846;

PathSegment line(double n0, double e0, double d0, double n1, double e1, double d1) {
  const SegmentResult result =
      make_line(NedPoint{R(n0), R(e0), R(d0)}, NedPoint{R(n1), R(e1), R(d1)});
  CHECK(result.error == PathError::kOk);
  return result.segment;
}

SegmentQuery at(const PathSegment& segment, double n, double e, double d) {
  return query_segment(segment, NedPoint{R(n), R(e), R(d)}, ArcHint{});
}

}  // namespace

TEST_GROUP(PathLine){};

TEST(PathLine, NorthboundLineHasCourseZeroAndStarboardIsEast) {
  const PathSegment seg = line(0, 0, 0, 100, 0, 0);
  const SegmentQuery east = at(seg, 50, 5, 0);
  DOUBLES_EQUAL(0.0, east.course_rad, kTol);
  DOUBLES_EQUAL(50.0, east.along_track_m, kTol);
  DOUBLES_EQUAL(5.0, east.cross_track_m, kTol);  // east of a northbound path: starboard
  const SegmentQuery west = at(seg, 50, -5, 0);
  DOUBLES_EQUAL(-5.0, west.cross_track_m, kTol);
}

TEST(PathLine, EastboundLineHasPortToTheNorth) {
  const PathSegment seg = line(0, 0, 0, 0, 100, 0);
  const SegmentQuery q = at(seg, 5, 50, 0);
  DOUBLES_EQUAL(kPi / 2, q.course_rad, kTol);
  DOUBLES_EQUAL(50.0, q.along_track_m, kTol);
  DOUBLES_EQUAL(-5.0, q.cross_track_m, kTol);
}

TEST(PathLine, SouthboundCourseIsPlusPiNotMinusPi) {
  const PathSegment seg = line(0, 0, 0, -10, 0, 0);
  DOUBLES_EQUAL(kPi, at(seg, -5, 0, 0).course_rad, 1e-6);
}

TEST(PathLine, DiagonalLineClosestPointProgressAndCrossTrackOnBothSides) {
  // (0,0,0) -> (30,40,10): length 50, tangent (0.6, 0.8), starboard normal (-0.8, 0.6).
  const PathSegment seg = line(0, 0, 0, 30, 40, 10);
  DOUBLES_EQUAL(50.0, segment_length_m(seg), kTol);

  const SegmentQuery port = at(seg, 30, 20, 3);
  DOUBLES_EQUAL(std::atan2(40.0, 30.0), port.course_rad, kTol);
  DOUBLES_EQUAL(30 * 0.6 + 20 * 0.8, port.along_track_m, kTol);   // 34
  DOUBLES_EQUAL(-30 * 0.8 + 20 * 0.6, port.cross_track_m, kTol);  // -12
  DOUBLES_EQUAL(34 * 0.6, port.closest.north_m, kTol);
  DOUBLES_EQUAL(34 * 0.8, port.closest.east_m, kTol);
  DOUBLES_EQUAL(10.0 * 34 / 50, port.depth_desired_m, kTol);  // 6.8
  DOUBLES_EQUAL(0.2, port.depth_slope, kTol);
  DOUBLES_EQUAL(3.0 - 6.8, port.vertical_track_m, kTol);  // above the path
  DOUBLES_EQUAL(0.0, port.curvature_per_m, 0.0);

  const SegmentQuery starboard = at(seg, 10, 30, 8);
  DOUBLES_EQUAL(10 * 0.6 + 30 * 0.8, starboard.along_track_m, kTol);   // 30
  DOUBLES_EQUAL(-10 * 0.8 + 30 * 0.6, starboard.cross_track_m, kTol);  // +10
  DOUBLES_EQUAL(8.0 - 6.0, starboard.vertical_track_m, kTol);          // below the path
}

TEST(PathLine, DepthIsHeldAtTheEndsOutsideTheSegment) {
  const PathSegment seg = line(0, 0, 2, 100, 0, 12);
  const SegmentQuery before = at(seg, -20, 0, 2);
  DOUBLES_EQUAL(-20.0, before.along_track_m, kTol);
  DOUBLES_EQUAL(2.0, before.depth_desired_m, kTol);
  DOUBLES_EQUAL(0.0, before.depth_slope, 0.0);
  const SegmentQuery beyond = at(seg, 130, 0, 0);
  DOUBLES_EQUAL(130.0, beyond.along_track_m, kTol);
  DOUBLES_EQUAL(12.0, beyond.depth_desired_m, kTol);
  DOUBLES_EQUAL(-12.0, beyond.vertical_track_m, kTol);
  const SegmentQuery middle = at(seg, 25, 0, 0);
  DOUBLES_EQUAL(4.5, middle.depth_desired_m, kTol);
  DOUBLES_EQUAL(0.1, middle.depth_slope, kTol);
}

TEST(PathLine, StartAndEndPointsAreTheWaypoints) {
  const PathSegment seg = line(1, 2, 3, 4, 6, 8);
  DOUBLES_EQUAL(1.0, segment_start(seg).north_m, 0.0);
  DOUBLES_EQUAL(8.0, segment_end(seg).down_m, 0.0);
  DOUBLES_EQUAL(5.0, segment_length_m(seg), kTol);
}

TEST(PathLine, CoincidentOrPurelyVerticalWaypointsAreRefused) {
  CHECK(make_line(NedPoint{R(1), R(1), R(0)}, NedPoint{R(1), R(1), R(0)}).error ==
        PathError::kZeroLength);
  CHECK(make_line(NedPoint{R(1), R(1), R(0)}, NedPoint{R(1), R(1), R(20)}).error ==
        PathError::kZeroLength);
}

TEST(PathLine, NonFiniteWaypointIsRefused) {
  CHECK(make_line(NedPoint{R(0), R(0), R(0)}, NedPoint{std::nanf(""), R(1), R(0)}).error ==
        PathError::kNotFinite);
}
