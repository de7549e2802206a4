// Path container and tracker: capacity, refusal of bad segments, segment switching,
// progress along the whole path, completion.
#include <CppUTest/TestHarness.h>

#include <cmath>

#include "firmware/core/guidance/path.hpp"
#include "firmware/core/guidance/path_tracker.hpp"

using auv::core::R;
using namespace auv::core::guidance;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kTol = 1e-3;

NedPoint ned(double n, double e, double d = 2.0) {
  return NedPoint{R(n), R(e), R(d)};
}

/// North 100 m, a right half-circle of radius 20 about (100, 20), south 100 m.
Path<4> racetrack() {
  Path<4> path;
  CHECK(path.add(make_line(ned(0, 0), ned(100, 0))) == PathError::kOk);
  ArcSpec arc;
  arc.centre_north_m = R(100);
  arc.centre_east_m = R(20);
  arc.radius_m = R(20);
  arc.start_bearing_rad = R(-kPi / 2);
  arc.sweep_rad = R(kPi);
  arc.direction = TurnDirection::kClockwise;
  arc.depth_m = R(2);
  CHECK(path.add(make_arc(arc)) == PathError::kOk);
  CHECK(path.add(make_line(ned(100, 40), ned(0, 40))) == PathError::kOk);
  return path;
}

}  // namespace

TEST_GROUP(PathContainer){};

TEST(PathContainer, AddBeyondCapacityIsRefused) {
  Path<2> path;
  CHECK(path.add(make_line(ned(0, 0), ned(1, 0))) == PathError::kOk);
  CHECK(path.add(make_line(ned(1, 0), ned(2, 0))) == PathError::kOk);
  CHECK(path.add(make_line(ned(2, 0), ned(3, 0))) == PathError::kFull);
  LONGS_EQUAL(2, path.size());
}

TEST(PathContainer, InvalidSegmentIsRefusedAndNotStored) {
  Path<3> path;
  CHECK(path.add(make_line(ned(0, 0), ned(0, 0))) == PathError::kZeroLength);
  PathSegment hand_made;
  hand_made.kind = SegmentKind::kArc;
  hand_made.arc.radius_m = R(0);
  hand_made.arc.sweep_rad = R(1);
  CHECK(path.add(hand_made) == PathError::kZeroRadius);
  CHECK(path.empty());
}

TEST(PathContainer, LengthIsTheSumOfHorizontalLengths) {
  const Path<4> path = racetrack();
  LONGS_EQUAL(3, path.size());
  DOUBLES_EQUAL(200 + 20 * kPi, path.length_m(), kTol);
  // The arc joins the lines: start (100, 0), end (100, 40).
  DOUBLES_EQUAL(100.0, segment_start(path.segments()[1]).north_m, 1e-4);
  DOUBLES_EQUAL(0.0, segment_start(path.segments()[1]).east_m, 1e-4);
  DOUBLES_EQUAL(40.0, segment_end(path.segments()[1]).east_m, 1e-4);
}

TEST_GROUP(PathTracking){};

TEST(PathTracking, SwitchesFromLineToArcToLineAndCompletes) {
  const Path<4> path = racetrack();
  PathTracker tracker;

  TrackResult r = tracker.update(path.segments(), ned(50, 1));
  LONGS_EQUAL(0, r.segment_index);
  DOUBLES_EQUAL(50.0, r.progress_m, kTol);
  DOUBLES_EQUAL(1.0, r.query.cross_track_m, kTol);
  CHECK_FALSE(r.switched);

  // 1 m past the end of the line: on the arc, seen from the centre (100, 20).
  r = tracker.update(path.segments(), ned(101, 0.5));
  CHECK(r.switched);
  LONGS_EQUAL(1, r.segment_index);
  const double phi = std::atan2(0.5 - 20, 101.0 - 100);
  const double rho = std::hypot(1.0, 0.5 - 20);
  DOUBLES_EQUAL(100 + 20 * (phi + kPi / 2), r.progress_m, kTol);
  DOUBLES_EQUAL(20 - rho, r.query.cross_track_m, kTol);
  DOUBLES_EQUAL(phi + kPi / 2, r.query.course_rad, 1e-4);

  r = tracker.update(path.segments(), ned(120, 20));  // bearing 0: a quarter round
  CHECK_FALSE(r.switched);
  DOUBLES_EQUAL(100 + 20 * kPi / 2, r.progress_m, kTol);
  DOUBLES_EQUAL(kPi / 2, r.query.course_rad, 1e-4);

  // Past the arc's end (bearing beyond 90 deg): on the southbound line, 1 m along it.
  r = tracker.update(path.segments(), ned(99, 41));
  CHECK(r.switched);
  LONGS_EQUAL(2, r.segment_index);
  DOUBLES_EQUAL(kPi, r.query.course_rad, 1e-5);
  DOUBLES_EQUAL(100 + 20 * kPi + 1, r.progress_m, kTol);
  DOUBLES_EQUAL(-1.0, r.query.cross_track_m, kTol);  // east of southbound: port
  CHECK_FALSE(r.complete);

  r = tracker.update(path.segments(), ned(-5, 40));
  CHECK(r.complete);
  LONGS_EQUAL(2, r.segment_index);
  DOUBLES_EQUAL(200 + 20 * kPi + 5, r.progress_m, kTol);

  // Completion is sticky; reset starts over.
  r = tracker.update(path.segments(), ned(50, 40));
  CHECK(r.complete);
  tracker.reset();
  r = tracker.update(path.segments(), ned(50, 40));
  CHECK_FALSE(r.complete);
  LONGS_EQUAL(0, r.segment_index);
}

TEST(PathTracking, SeveralShortSegmentsArePassedInOneUpdate) {
  Path<3> path;
  CHECK(path.add(make_line(ned(0, 0), ned(10, 0))) == PathError::kOk);
  CHECK(path.add(make_line(ned(10, 0), ned(20, 0))) == PathError::kOk);
  CHECK(path.add(make_line(ned(20, 0), ned(100, 0))) == PathError::kOk);
  PathTracker tracker;
  const TrackResult r = tracker.update(path.segments(), ned(25, -2));
  CHECK(r.switched);
  LONGS_EQUAL(2, r.segment_index);
  DOUBLES_EQUAL(25.0, r.progress_m, kTol);
  DOUBLES_EQUAL(-2.0, r.query.cross_track_m, kTol);
}

TEST(PathTracking, ProgressNotPastTheEndDoesNotSwitch) {
  const Path<4> path = racetrack();
  PathTracker tracker;
  const TrackResult r = tracker.update(path.segments(), ned(99.9, 5));
  LONGS_EQUAL(0, r.segment_index);
  CHECK_FALSE(r.switched);
}

TEST(PathTracking, EmptyPathAndBadPositionAreReported) {
  PathTracker tracker;
  CHECK(tracker.update(std::span<const PathSegment>{}, ned(0, 0)).status ==
        TrackStatus::kEmptyPath);
  const Path<4> path = racetrack();
  CHECK(tracker.update(path.segments(), ned(std::nan(""), 0)).status ==
        TrackStatus::kInvalidPosition);
}
