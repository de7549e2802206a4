// Corner rounding: the arc is tangent to both legs, joins them without a gap (also in
// depth, across a change of slope), turns the right way, departs from the polyline by
// R (1 - cos(theta/2)) at most; small turns stay kinks; legs too short for their corners
// are refused, by the guidance too, which then keeps its last path.
#include <CppUTest/TestHarness.h>

#include <cmath>
#include <vector>

#include "firmware/core/guidance/corner_rounding.hpp"
#include "firmware/core/guidance/guidance.hpp"

using auv::core::R;
using namespace auv::core::guidance;

namespace {

constexpr double kPi = 3.14159265358979323846;

PathSegment line(double n0, double e0, double d0, double n1, double e1, double d1) {
  return make_line({R(n0), R(e0), R(d0)}, {R(n1), R(e1), R(d1)}).segment;
}

/// Two legs of 100 m from the waypoint (100, 0, 10): the first due north, the second
/// turned by turn_deg (> 0 to starboard), the second descending by drop_m.
std::vector<PathSegment> corner(double turn_deg, double drop_m = 0.0) {
  const double a = turn_deg * kPi / 180.0;
  return {line(0, 0, 10, 100, 0, 10),
          line(100, 0, 10, 100 + 100 * std::cos(a), 100 * std::sin(a), 10 + drop_m)};
}

double distance(const NedPoint& a, const NedPoint& b) {
  return std::sqrt(std::pow(double(a.north_m - b.north_m), 2) +
                   std::pow(double(a.east_m - b.east_m), 2) +
                   std::pow(double(a.down_m - b.down_m), 2));
}

/// Horizontal distance of (n, e) from the segment p0-p1.
double from_segment(double n, double e, const NedPoint& p0, const NedPoint& p1) {
  const double dn = double(p1.north_m - p0.north_m), de = double(p1.east_m - p0.east_m);
  double t = ((n - double(p0.north_m)) * dn + (e - double(p0.east_m)) * de) / (dn * dn + de * de);
  t = std::fmin(1.0, std::fmax(0.0, t));
  return std::hypot(n - (double(p0.north_m) + t * dn), e - (double(p0.east_m) + t * de));
}

/// Largest horizontal distance of the arc from the polyline of legs.
double arc_departure(const PathSegment& arc, const std::vector<PathSegment>& legs) {
  double worst = 0.0;
  for (int k = 0; k <= 200; ++k) {
    const double swept = double(arc.arc.sweep_rad) * k / 200.0;
    const double sense = arc.arc.direction == TurnDirection::kClockwise ? 1.0 : -1.0;
    const double bearing = double(arc.arc.start_bearing_rad) + sense * swept;
    const double n = double(arc.arc.centre_north_m) + double(arc.arc.radius_m) * std::cos(bearing);
    const double e = double(arc.arc.centre_east_m) + double(arc.arc.radius_m) * std::sin(bearing);
    double nearest = 1e9;
    for (const PathSegment& l : legs) {
      nearest = std::fmin(nearest, from_segment(n, e, l.line.start, l.line.end));
    }
    worst = std::fmax(worst, nearest);
  }
  return worst;
}

}  // namespace

TEST_GROUP(CornerRounding){};

TEST(CornerRounding, ARightAngleBecomesATangentArcThatJoinsBothLegs) {
  const auto legs = corner(90.0);
  Path<8> out;
  const CornerResult r = round_corners(legs, R(20), out);
  CHECK(r.error == CornerError::kOk);
  LONGS_EQUAL(3, out.size());
  const auto s = out.segments();
  CHECK(s[1].kind == SegmentKind::kArc);
  CHECK(s[1].arc.direction == TurnDirection::kClockwise);  // a turn to starboard
  DOUBLES_EQUAL(20.0, double(s[1].arc.radius_m), 1e-6);
  DOUBLES_EQUAL(kPi / 2, double(s[1].arc.sweep_rad), 1e-5);
  // T = R tan(45 deg) = 20 m: the first leg ends 20 m before the waypoint.
  DOUBLES_EQUAL(80.0, double(s[0].line.end.north_m), 1e-4);
  DOUBLES_EQUAL(0.0, distance(segment_end(s[0]), segment_start(s[1])), 1e-4);
  DOUBLES_EQUAL(0.0, distance(segment_end(s[1]), segment_start(s[2])), 1e-4);
  DOUBLES_EQUAL(20.0, double(s[2].line.start.east_m), 1e-4);
  // Centre 20 m to starboard of the first leg: (80, 20).
  DOUBLES_EQUAL(80.0, double(s[1].arc.centre_north_m), 1e-4);
  DOUBLES_EQUAL(20.0, double(s[1].arc.centre_east_m), 1e-4);
  DOUBLES_EQUAL(20.0 * (1.0 - std::cos(kPi / 4)), arc_departure(s[1], legs), 0.01);
}

TEST(CornerRounding, APortTurnTurnsCounterClockwiseAndLeavesAlongTheSecondLeg) {
  const auto legs = corner(-35.0);
  Path<8> out;
  CHECK(round_corners(legs, R(20), out).error == CornerError::kOk);
  const auto s = out.segments();
  LONGS_EQUAL(3, out.size());
  CHECK(s[1].arc.direction == TurnDirection::kCounterClockwise);
  DOUBLES_EQUAL(35.0 * kPi / 180.0, double(s[1].arc.sweep_rad), 1e-5);
  // Tangent at both ends: the path's course at the arc's start is the first leg's, at its
  // end the second leg's (queried just inside the arc).
  const SegmentQuery at_start = query_segment(s[1], segment_start(s[1]), ArcHint{});
  DOUBLES_EQUAL(0.0, double(at_start.course_rad), 1e-4);
  const SegmentQuery at_end = query_segment(s[1], segment_end(s[1]), ArcHint{});
  DOUBLES_EQUAL(-35.0 * kPi / 180.0, double(at_end.course_rad), 1e-4);
  DOUBLES_EQUAL(0.0, distance(segment_end(s[1]), segment_start(s[2])), 1e-4);
  const double t = 20.0 * std::tan(17.5 * kPi / 180.0);
  DOUBLES_EQUAL(100.0 - t, double(s[0].line.end.north_m), 1e-4);
  DOUBLES_EQUAL(20.0 * (1.0 - std::cos(17.5 * kPi / 180.0)), arc_departure(s[1], legs), 0.005);
}

TEST(CornerRounding, AChangeOfSlopeIsSpreadOverTheArcWithoutAStepInDepth) {
  // 15 m down over the second leg's 100 m (8.5 deg): depth continuous at both arc ends.
  const auto legs = corner(25.0, 15.0);
  Path<8> out;
  CHECK(round_corners(legs, R(20), out).error == CornerError::kOk);
  const auto s = out.segments();
  const double t = 20.0 * std::tan(12.5 * kPi / 180.0);
  DOUBLES_EQUAL(10.0, double(segment_start(s[1]).down_m), 1e-4);  // still on the level leg
  DOUBLES_EQUAL(10.0 + 15.0 * t / 100.0, double(segment_end(s[1]).down_m), 1e-4);
  DOUBLES_EQUAL(0.0, distance(segment_end(s[1]), segment_start(s[2])), 1e-4);
  DOUBLES_EQUAL(25.0, double(segment_end(s[2]).down_m), 1e-4);
}

TEST(CornerRounding, TurnsBelowOneDegreeStayKinks) {
  const auto legs = corner(0.8);
  Path<8> out;
  CHECK(round_corners(legs, R(20), out).error == CornerError::kOk);
  LONGS_EQUAL(2, out.size());
  CHECK_FALSE(corner_between(legs[0], legs[1], R(20)).rounded);
  CHECK(corner_between(corner(1.2)[0], corner(1.2)[1], R(20)).rounded);
}

TEST(CornerRounding, ALegShorterThanItsCornersTangentsIsRefused) {
  // Two 90 deg corners 30 m apart need 20 + 20 m of the middle leg.
  const std::vector<PathSegment> legs{line(0, 0, 10, 100, 0, 10), line(100, 0, 10, 100, 30, 10),
                                      line(100, 30, 10, 0, 30, 10)};
  Path<8> out;
  const CornerResult r = round_corners(legs, R(20), out);
  CHECK(r.error == CornerError::kLegTooShort);
  LONGS_EQUAL(1, r.index);
  LONGS_EQUAL(0, out.size());
  CHECK(round_corners(legs, R(15), out).error == CornerError::kOk);  // 15 + 15 <= 30
  // The middle leg is consumed whole (its tangent points meet): line, arc, arc, line.
  LONGS_EQUAL(4, out.size());
  DOUBLES_EQUAL(0.0, distance(segment_end(out.segments()[1]), segment_start(out.segments()[2])),
                1e-4);
}

TEST(CornerRounding, ArcsAndHelicesAreLeftAsTheyAre) {
  std::vector<PathSegment> legs{line(0, 0, 10, 100, 0, 10)};
  ArcSpec a;
  a.centre_north_m = R(100);
  a.centre_east_m = R(30);
  a.radius_m = R(30);
  a.start_bearing_rad = R(-kPi / 2);
  a.sweep_rad = R(kPi);
  a.depth_m = R(10);
  legs.push_back(make_arc(a).segment);
  Path<8> out;
  CHECK(round_corners(legs, R(20), out).error == CornerError::kOk);
  LONGS_EQUAL(2, out.size());
}

TEST(CornerRounding, TheGuidanceRoundsItsPathAndKeepsTheLastOneWhenALegIsTooShort) {
  GuidanceConfig config;
  config.corner_radius_m = R(20);
  Guidance g;
  CHECK(g.configure(config) == GuidanceError::kOk);
  const auto legs = corner(90.0);
  CHECK(g.set_path(legs) == GuidanceError::kOk);
  LONGS_EQUAL(3, g.path().size());
  const std::vector<PathSegment> tight{line(0, 0, 10, 100, 0, 10), line(100, 0, 10, 100, 30, 10),
                                       line(100, 30, 10, 0, 30, 10)};
  CHECK(g.set_path(tight) == GuidanceError::kCornerTooTight);
  LONGS_EQUAL(3, g.path().size());  // the corner before stays
  config.corner_radius_m = R(-1);
  CHECK(validate(config) == GuidanceError::kBadCornerRadius);
  config.corner_radius_m = R(20);
  config.turn_preview_s = R(-1);
  CHECK(validate(config) == GuidanceError::kBadTurnPreview);
  DOUBLES_EQUAL(0.0, double(GuidanceConfig{}.corner_radius_m), 0.0);  // the paper's: none
}

TEST(CornerRounding, TheTurnPreviewFeedsTheArcsTurnRateForwardBeforeTheArcBegins) {
  // A line due north to (100, 0), then a 90 deg arc of 20 m to starboard, then east.
  GuidanceConfig config;
  config.corner_radius_m = R(20);
  config.turn_preview_s = R(2);  // 3.6 m at 1.8 m/s
  Guidance g;
  CHECK(g.configure(config) == GuidanceError::kOk);
  CHECK(g.set_path(corner(90.0)) == GuidanceError::kOk);
  const auto rate_at = [&g](double north) {
    g.reset();
    GuidanceInputs in;
    in.position = NedPoint{R(north), R(0), R(10)};
    in.surge_mps = R(1.8);
    in.ground_north_mps = R(1.8);
    return double(g.update(in, R(0.1)).path_turn_rate_rps);
  };
  DOUBLES_EQUAL(0.0, rate_at(75.0), 1e-6);         // 5 m before the arc (it starts at 80 m)
  DOUBLES_EQUAL(1.8 / 20.0, rate_at(77.0), 1e-3);  // 3 m before: the arc's rate, ahead
  config.turn_preview_s = R(0);
  CHECK(g.configure(config) == GuidanceError::kOk);
  CHECK(g.set_path(corner(90.0)) == GuidanceError::kOk);
  DOUBLES_EQUAL(0.0, rate_at(77.0), 1e-6);  // without the preview: at the closest point only
}

TEST(CornerRounding, AShortArcGetsItsOwnTurnOnlyFromThePreview) {
  // A 5 deg corner: an arc of 1.75 m, shorter than the 3.6 m preview. From its start the
  // preview point lies on the line after it: no feedforward left for the turn already given.
  GuidanceConfig config;
  config.corner_radius_m = R(20);
  config.turn_preview_s = R(2);
  Guidance g;
  CHECK(g.configure(config) == GuidanceError::kOk);
  CHECK(g.set_path(corner(5.0)) == GuidanceError::kOk);
  const PathSegment arc = g.path()[1];
  const NedPoint start = segment_start(arc);
  GuidanceInputs in;
  in.position = NedPoint{start.north_m + R(0.05), start.east_m, R(10)};
  in.surge_mps = R(1.8);
  in.ground_north_mps = R(1.8);
  DOUBLES_EQUAL(0.0, double(g.update(in, R(0.1)).path_turn_rate_rps), 1e-6);
}

TEST(CornerRounding, TheTurnEasesWithAShorterPreviewThanItStarts) {
  // The 90 deg corner rounded with 20 m: the arc about (80, 20) from (80, 0) to (100, 20).
  // The preview is 2 s (3.6 m at 1.8 m/s) where the turn starts; where it ends ahead, 0.8 of
  // that (2.88 m): the vehicle takes a yaw rate off faster than it builds one.
  GuidanceConfig config;
  config.corner_radius_m = R(20);
  config.turn_preview_s = R(2);
  DOUBLES_EQUAL(0.8, double(config.turn_preview_exit_fraction), 1e-6);
  Guidance g;
  const auto rate_before_end = [&g](double left_m) {
    g.reset();
    const double b = -left_m / 20.0;  // bearing from the centre, 0 at the arc's end
    GuidanceInputs in;
    in.position = NedPoint{R(80.0 + 20.0 * std::cos(b)), R(20.0 + 20.0 * std::sin(b)), R(10)};
    in.heading_rad = R(b + kPi / 2);
    in.surge_mps = R(1.8);
    in.ground_north_mps = R(-1.8 * std::sin(b));
    in.ground_east_mps = R(1.8 * std::cos(b));
    const GuidanceOutput out = g.update(in, R(0.1));
    LONGS_EQUAL(1, out.segment_index);
    return double(out.path_turn_rate_rps);
  };
  CHECK(g.configure(config) == GuidanceError::kOk);
  CHECK(g.set_path(corner(90.0)) == GuidanceError::kOk);
  DOUBLES_EQUAL(1.8 / 20.0, rate_before_end(3.2), 1e-3);  // inside 3.6 m, outside 2.88 m
  DOUBLES_EQUAL(0.0, rate_before_end(2.6), 1e-6);
  config.turn_preview_exit_fraction = R(1);  // the entry's preview at the exit too
  CHECK(g.configure(config) == GuidanceError::kOk);
  CHECK(g.set_path(corner(90.0)) == GuidanceError::kOk);
  DOUBLES_EQUAL(0.0, rate_before_end(3.2), 1e-6);
  config.turn_preview_exit_fraction = R(1.01);
  CHECK(validate(config) == GuidanceError::kBadTurnPreview);
  config.turn_preview_exit_fraction = R(-0.01);
  CHECK(validate(config) == GuidanceError::kBadTurnPreview);
}
