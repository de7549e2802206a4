// The truth track against hand-computed points on a line, a helix and a two-segment path.
#include <cmath>
#include <numbers>

#include "firmware/core/guidance/path_segment.hpp"
#include "host_sim/mission/truth_track.hpp"

#include <CppUTest/TestHarness.h>

using namespace auv::sim;
namespace g = auv::core::guidance;

namespace {
constexpr double kPi = std::numbers::pi;
g::PathSegment line(float n0, float e0, float z0, float n1, float e1, float z1) {
  const g::SegmentResult r = g::make_line({n0, e0, z0}, {n1, e1, z1});
  CHECK(r.error == g::PathError::kOk);
  return r.segment;
}
g::PathSegment paper_helix() {
  g::HelixSpec h;
  h.radius_m = 30.0f;
  h.start_bearing_rad = static_cast<float>(kPi / 2);
  h.turns = 3.0f;
  h.direction = g::TurnDirection::kClockwise;
  h.start_depth_m = 0.5f;
  h.depth_change_per_turn_m = 10.0f;
  const g::SegmentResult r = g::make_helix(h);
  CHECK(r.error == g::PathError::kOk);
  return r.segment;
}
}  // namespace

TEST_GROUP(TruthTrack){};

TEST(TruthTrack, LineNorthward) {
  const TruthTrack t({line(0, 0, 5, 100, 0, 5)});
  const TrackError e = t.at(50.0, 3.0, 7.0);
  DOUBLES_EQUAL(3.0, e.cross_track_m, 1e-12);  // east of a northward line: starboard
  DOUBLES_EQUAL(2.0, e.depth_error_m, 1e-12);
  DOUBLES_EQUAL(50.0, e.progress_m, 1e-12);
  DOUBLES_EQUAL(-4.0, t.at(20.0, -4.0, 5.0).cross_track_m, 1e-12);
  DOUBLES_EQUAL(100.0, t.length_m(), 1e-12);
}

TEST(TruthTrack, DescendingLineDepthAtTheReferencePoint) {
  const TruthTrack t({line(0, 0, 0, 0, 100, 20)});  // eastward, 0 -> 20 m deep
  const TrackError e = t.at(1.0, 25.0, 4.0);
  DOUBLES_EQUAL(-1.0, e.cross_track_m, 1e-12);  // north of an eastward line: port
  DOUBLES_EQUAL(-1.0, e.depth_error_m, 1e-12);  // the path is at 5 m there
  DOUBLES_EQUAL(25.0, e.progress_m, 1e-12);
}

TEST(TruthTrack, HelixPicksTheTurnNearestInDepth) {
  // Clockwise from bearing 90 deg: bearing 180 deg (due south) is a quarter turn on, then
  // every full turn. At 13.3 m the nearest is the second pass (1.25 turns, path at 13.0 m).
  const TruthTrack t({paper_helix()});
  const TrackError e = t.at(-28.0, 0.0, 13.3);
  DOUBLES_EQUAL(2.0, e.cross_track_m, 1e-5);  // inside a right-hand turn: starboard
  DOUBLES_EQUAL(0.3, e.depth_error_m, 1e-5);
  DOUBLES_EQUAL(30.0 * 2.0 * kPi * 1.25, e.progress_m, 1e-4);
  const TrackError outside = t.at(-31.0, 0.0, 3.0);  // first pass, 3.0 m there
  DOUBLES_EQUAL(-1.0, outside.cross_track_m, 1e-5);
  DOUBLES_EQUAL(0.0, outside.depth_error_m, 1e-5);
}

TEST(TruthTrack, ProgressAddsUpOverSegments) {
  const TruthTrack t({line(0, 0, 5, 100, 0, 5), line(100, 0, 5, 100, 50, 5)});
  const TrackError e = t.at(99.0, 20.0, 5.0);
  CHECK_EQUAL(1, e.segment);
  DOUBLES_EQUAL(120.0, e.progress_m, 1e-12);
  DOUBLES_EQUAL(1.0, e.cross_track_m, 1e-12);  // south of an eastward line: starboard
  DOUBLES_EQUAL(150.0, t.length_m(), 1e-12);
}

TEST(TruthTrack, Divergence) {
  CHECK(!diverged({49.0, 0.0, 0.0, 0}, 50.0));
  CHECK(diverged({-51.0, 0.0, 0.0, 0}, 50.0));
  CHECK(diverged({0.0, 60.0, 0.0, 0}, 50.0));
  CHECK(!diverged({1e6, 0.0, 0.0, 0}, 0.0));
}
