// Helices: depth along the swept arc, and turn continuity of the stateful tracker.
#include <CppUTest/TestHarness.h>

#include <array>
#include <cmath>

#include "firmware/core/guidance/paper_mission.hpp"
#include "firmware/core/guidance/path_segment.hpp"
#include "firmware/core/guidance/path_tracker.hpp"

using auv::core::R;
using namespace auv::core::guidance;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

// The paper's spiral, written out here rather than taken from the factory.
constexpr double kRadius = 30.0;
constexpr double kStartBearingDeg = 90.0;
constexpr double kStartDepth = 0.5;
constexpr double kPerTurn = 10.0;

PathSegment spiral() {
  HelixSpec spec;
  spec.radius_m = R(kRadius);
  spec.start_bearing_rad = R(kStartBearingDeg * kDeg);
  spec.turns = R(3);
  spec.direction = TurnDirection::kClockwise;
  spec.start_depth_m = R(kStartDepth);
  spec.depth_change_per_turn_m = R(kPerTurn);
  const SegmentResult result = make_helix(spec);
  CHECK(result.error == PathError::kOk);
  return result.segment;
}

/// Point on the helix's circle, `swept_deg` clockwise from its start, at `rho` [m].
NedPoint on_circle(double swept_deg, double rho, double down) {
  const double bearing = (kStartBearingDeg + swept_deg) * kDeg;
  return NedPoint{R(rho * std::cos(bearing)), R(rho * std::sin(bearing)), R(down)};
}

double helix_depth(double swept_deg) {
  return kStartDepth + kPerTurn * swept_deg / 360.0;
}

}  // namespace

TEST_GROUP(PathHelix){};

TEST(PathHelix, LengthEndsAndDepthSlope) {
  const PathSegment seg = spiral();
  DOUBLES_EQUAL(3 * 2 * kPi * kRadius, segment_length_m(seg), 1e-2);
  DOUBLES_EQUAL(0.0, segment_start(seg).north_m, 1e-4);
  DOUBLES_EQUAL(30.0, segment_start(seg).east_m, 1e-4);
  DOUBLES_EQUAL(0.5, segment_start(seg).down_m, 0.0);
  DOUBLES_EQUAL(0.0, segment_end(seg).north_m, 1e-3);
  DOUBLES_EQUAL(30.0, segment_end(seg).east_m, 1e-3);
  DOUBLES_EQUAL(30.5, segment_end(seg).down_m, 1e-3);

  const SegmentQuery q = query_segment(seg, on_circle(90, kRadius, 3.0), ArcHint{});
  DOUBLES_EQUAL(kRadius * kPi / 2, q.along_track_m, 1e-3);
  DOUBLES_EQUAL(helix_depth(90), q.depth_desired_m, 1e-4);  // 3.0
  DOUBLES_EQUAL(kPerTurn / (2 * kPi * kRadius), q.depth_slope, 1e-6);
  DOUBLES_EQUAL(3.0 - helix_depth(90), q.vertical_track_m, 1e-4);
  DOUBLES_EQUAL(-kPi / 2, q.course_rad, 1e-4);  // at the south point, turning right: west
}

TEST(PathHelix, PaperStartIsFiveMetresToPortHeadingSouth) {
  const StartPose pose = paper_start_pose();
  DOUBLES_EQUAL(35.0, pose.position.east_m, 0.0);
  DOUBLES_EQUAL(kPi / 2, pose.heading_rad, 1e-6);
  const SegmentResult made = make_paper_spiral();
  CHECK(made.error == PathError::kOk);
  const SegmentQuery q = query_segment(made.segment, pose.position, ArcHint{});
  DOUBLES_EQUAL(kPi, q.course_rad, 1e-5);      // clockwise at the east point: south
  DOUBLES_EQUAL(-5.0, q.cross_track_m, 1e-4);  // outside a right turn
  DOUBLES_EQUAL(0.0, q.along_track_m, 1e-4);
  DOUBLES_EQUAL(0.5, q.depth_desired_m, 1e-6);
  DOUBLES_EQUAL(0.0, q.vertical_track_m, 1e-6);
}

TEST(PathHelix, TrackerFollowsTheTurnsContinuouslyAcrossPlusMinusPi) {
  const std::array<PathSegment, 1> path{spiral()};
  PathTracker tracker;
  // 2.5 turns in 5-degree steps; the bearing crosses +-180 deg five times.
  for (int k = 0; k <= 180; ++k) {
    const double swept = 5.0 * k;
    const TrackResult r = tracker.update(path, on_circle(swept, kRadius, helix_depth(swept)));
    CHECK(r.status == TrackStatus::kOk);
    DOUBLES_EQUAL(kRadius * swept * kDeg, r.progress_m, 2e-2);
    DOUBLES_EQUAL(helix_depth(swept), r.query.depth_desired_m, 1e-3);
    DOUBLES_EQUAL(0.0, r.query.vertical_track_m, 1e-3);
    CHECK_FALSE(r.complete);
  }
  // Without the history, the same point is taken on the first turn.
  const SegmentQuery fresh = query_segment(path[0], on_circle(870, kRadius, 0), ArcHint{});
  DOUBLES_EQUAL(kRadius * 150 * kDeg, fresh.along_track_m, 1e-3);
}

TEST(PathHelix, PointAtAnotherTurnsDepthStaysOnTheCurrentTurn) {
  const std::array<PathSegment, 1> path{spiral()};
  PathTracker tracker;
  for (int k = 0; k <= 13; ++k) {  // to 390 deg: on the second turn
    const double swept = 30.0 * k;
    (void)tracker.update(path, on_circle(swept, kRadius, helix_depth(swept)));
  }
  // Same horizontal point, but at the first turn's depth there (and then the third's):
  // every turn is equally close in plane, so the tracker must stay on the second one.
  const TrackResult shallow = tracker.update(path, on_circle(390, kRadius, helix_depth(30)));
  DOUBLES_EQUAL(kRadius * 390 * kDeg, shallow.progress_m, 1e-2);
  DOUBLES_EQUAL(helix_depth(390), shallow.query.depth_desired_m, 1e-3);
  DOUBLES_EQUAL(helix_depth(30) - helix_depth(390), shallow.query.vertical_track_m, 1e-3);
  const TrackResult deep = tracker.update(path, on_circle(390, kRadius, helix_depth(750)));
  DOUBLES_EQUAL(kRadius * 390 * kDeg, deep.progress_m, 1e-2);
  DOUBLES_EQUAL(+kPerTurn, deep.query.vertical_track_m, 1e-3);
}

TEST(PathHelix, StepBackwardsUnwindsWithoutJumpingATurn) {
  const std::array<PathSegment, 1> path{spiral()};
  PathTracker tracker;
  for (int k = 0; k <= 16; ++k) {  // to 480 deg
    (void)tracker.update(path, on_circle(30.0 * k, kRadius, 0));
  }
  // Back by 170 deg in one step (under half a turn): unwinds, stays continuous.
  const TrackResult back = tracker.update(path, on_circle(310, 25, 0));
  DOUBLES_EQUAL(kRadius * 310 * kDeg, back.progress_m, 1e-2);
}

TEST(PathHelix, CompleteAfterTheThirdTurnAndKeepsCircling) {
  const std::array<PathSegment, 1> path{spiral()};
  PathTracker tracker;
  TrackResult r;
  for (int k = 0; k <= 108; ++k) {  // 1080 deg = 3 turns exactly: not beyond yet
    r = tracker.update(path, on_circle(10.0 * k - 0.5, kRadius, 0));
  }
  CHECK_FALSE(r.complete);
  r = tracker.update(path, on_circle(1081, kRadius, 0));
  CHECK(r.complete);
  DOUBLES_EQUAL(kRadius * 1081 * kDeg, r.progress_m, 2e-2);
  DOUBLES_EQUAL(30.5, r.query.depth_desired_m, 1e-3);  // held at the end depth
  DOUBLES_EQUAL(0.0, r.query.depth_slope, 0.0);
  r = tracker.update(path, on_circle(1100, kRadius, 0));
  CHECK(r.complete);
}

TEST(PathHelix, NonPositiveTurnsAreRefused) {
  HelixSpec spec = paper_spiral_spec();
  spec.turns = R(0);
  CHECK(make_helix(spec).error == PathError::kBadSweep);
  spec.turns = R(-1);
  CHECK(make_helix(spec).error == PathError::kBadSweep);
  spec.turns = R(1);
  spec.radius_m = R(0);
  CHECK(make_helix(spec).error == PathError::kZeroRadius);
}
