// The heading lead (GuidanceConfig::heading_lead_s): the reference's target leads psi_d by
// the path's course change over heading_lead_s of travel ahead, counted on short arcs only
// (whole up to kLeadArcFullM, fading out to twice that) and only as far as their turn rate
// nears the reference's rate limit (kLeadRateFrom), so that a hard corner's new course is
// asked for before the vehicle reaches it while a long arc or a helix, where the lead would
// be a steady inward bias, gets none. The length is that of the whole arc, also when it
// comes in pieces that continue one another.
#include <cmath>
#include <limits>
#include <span>
#include <vector>

#include "firmware/core/guidance/guidance.hpp"

// CppUTest last: its leak-detection macros redefine new.
#include <CppUTest/TestHarness.h>

using auv::core::R;
using auv::core::Real;
using namespace auv::core::guidance;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kSpeedMps = 1.8;

PathSegment line(double n0, double e0, double n1, double e1) {
  return make_line({R(n0), R(e0), R(10)}, {R(n1), R(e1), R(10)}).segment;
}

/// Due north to (100, 0), then arcs of 20 m to starboard about (100, 20), one per sweep in
/// `sweeps_deg`, each starting where the one before ends (pieces of one arc), then a line on.
std::vector<PathSegment> line_then_arcs(const std::vector<double>& sweeps_deg) {
  std::vector<PathSegment> path{line(0, 0, 100, 0)};
  double bearing_deg = -90.0;  // (100, 0) seen from the centre
  for (const double sweep_deg : sweeps_deg) {
    ArcSpec spec;
    spec.centre_north_m = R(100);
    spec.centre_east_m = R(20);
    spec.radius_m = R(20);
    spec.start_bearing_rad = R(bearing_deg * kPi / 180.0);
    spec.sweep_rad = R(sweep_deg * kPi / 180.0);
    spec.direction = TurnDirection::kClockwise;
    spec.depth_m = R(10);
    const SegmentResult arc = make_arc(spec);
    CHECK(arc.error == PathError::kOk);
    path.push_back(arc.segment);
    bearing_deg += sweep_deg;
  }
  const NedPoint end = segment_end(path.back());
  const double course = (bearing_deg + 90.0) * kPi / 180.0;
  path.push_back(line(double(end.north_m), double(end.east_m),
                      double(end.north_m) + 50.0 * std::cos(course),
                      double(end.east_m) + 50.0 * std::sin(course)));
  return path;
}

/// `path` mirrored about the north axis: every turn the other way.
std::vector<PathSegment> mirrored(std::vector<PathSegment> path) {
  for (PathSegment& s : path) {
    s.line.start.east_m = -s.line.start.east_m;
    s.line.end.east_m = -s.line.end.east_m;
    s.arc.centre_east_m = -s.arc.centre_east_m;
    s.arc.start_bearing_rad = -s.arc.start_bearing_rad;
    s.arc.direction = TurnDirection::kCounterClockwise;
  }
  return path;
}

GuidanceInputs heading_north_at(double north_m) {
  GuidanceInputs in;
  in.position = NedPoint{R(north_m), R(0), R(10)};
  in.surge_mps = R(kSpeedMps);
  in.ground_north_mps = R(kSpeedMps);
  return in;
}

/// The lead one update gives at `north_m` on the first line, with heading_lead_s = 1 s (and
/// the reference's rate limit, 0 = none).
double lead_at(const std::vector<PathSegment>& path, double north_m, double lead_s = 1.0,
               double max_rate_rps = 0.0) {
  GuidanceConfig config;
  config.heading_lead_s = R(lead_s);
  config.heading_reference.max_rate_rps = R(max_rate_rps);
  Guidance g;
  CHECK(g.configure(config) == GuidanceError::kOk);
  CHECK(g.set_path(path) == GuidanceError::kOk);
  return double(g.update(heading_north_at(north_m), R(0.1)).heading_lead_rad);
}

/// On line_then_arcs' arcs at `bearing_deg` from their centre, moving along them.
GuidanceInputs on_the_arcs_at(double bearing_deg) {
  const double bearing = bearing_deg * kPi / 180.0;
  const double course = bearing + kPi / 2.0;
  GuidanceInputs in;
  in.position =
      NedPoint{R(100.0 + 20.0 * std::cos(bearing)), R(20.0 + 20.0 * std::sin(bearing)), R(10)};
  in.heading_rad = R(course);
  in.surge_mps = R(kSpeedMps);
  in.ground_north_mps = R(kSpeedMps * std::cos(course));
  in.ground_east_mps = R(kSpeedMps * std::sin(course));
  return in;
}

/// Flies `g` along line_then_arcs' path, on it at kSpeedMps a tick of 0.1 s, from 5 m
/// before the arcs until the bearing from their centre passes bearing_deg: the last output.
GuidanceOutput fly_to_bearing(Guidance& g, double bearing_deg) {
  GuidanceOutput out;
  for (double north = 95.0; north < 100.0; north += 0.18) {
    out = g.update(heading_north_at(north), R(0.1));
  }
  for (double b = -90.0; b < bearing_deg; b += 0.18 / 20.0 * 180.0 / kPi) {
    out = g.update(on_the_arcs_at(b), R(0.1));
  }
  return out;
}

}  // namespace

TEST_GROUP(HeadingLead){};

TEST(HeadingLead, AShortArcsTurnWithinTheLeadIsAskedForAhead) {
  // One 40 deg arc (14.0 m, shorter than kLeadArcFullM): the lead is its turn over the part
  // of the 1.8 m ahead that lies on it, to starboard.
  const std::vector<PathSegment> path = line_then_arcs({40.0});
  DOUBLES_EQUAL(0.0, lead_at(path, 97.0), 1e-6);                    // 3 m before the arc
  DOUBLES_EQUAL(0.8 / 20.0, lead_at(path, 99.0), 1e-4);             // 0.8 m of it ahead
  DOUBLES_EQUAL(0.0, lead_at(path, 99.0, 0.0), 0.0);                // off: the paper's
  DOUBLES_EQUAL(-0.8 / 20.0, lead_at(mirrored(path), 99.0), 1e-4);  // to port: the other sign
}

TEST(HeadingLead, TheReferenceTurnsTowardsTheLead) {
  // The same inputs for 3 s: with the lead (0.04 rad) the reference has turned to starboard
  // by about 0.04 (1 - (1 + omega t) exp(-omega t)) = 0.018 rad (omega = 0.5 rad/s).
  const std::vector<PathSegment> path = line_then_arcs({40.0});
  double reference_rad[2] = {0.0, 0.0};
  for (int with_lead = 0; with_lead < 2; ++with_lead) {
    GuidanceConfig config;
    config.heading_lead_s = R(with_lead == 1 ? 1.0 : 0.0);
    Guidance g;
    CHECK(g.configure(config) == GuidanceError::kOk);
    CHECK(g.set_path(path) == GuidanceError::kOk);
    for (int tick = 0; tick < 30; ++tick) {
      reference_rad[with_lead] = double(g.update(heading_north_at(99.0), R(0.1)).heading_ref_rad);
    }
  }
  DOUBLES_EQUAL(0.0, reference_rad[0], 1e-6);
  DOUBLES_EQUAL(0.018, reference_rad[1], 0.003);
}

TEST(HeadingLead, LongerArcsFadeOutAndALongOneGetsNone) {
  // 0.8 m of the arc ahead in each case; the weight is 2 - L / 18 m between 18 and 36 m.
  const double turn_rad = 0.8 / 20.0;
  const double l90 = 20.0 * kPi / 2.0;  // 31.4 m
  DOUBLES_EQUAL(turn_rad * (2.0 - l90 / kLeadArcFullM), lead_at(line_then_arcs({90.0}), 99.0),
                1e-4);
  DOUBLES_EQUAL(0.0, lead_at(line_then_arcs({150.0}), 99.0), 1e-6);  // 52.4 m
  DOUBLES_EQUAL(0.0, lead_at(line_then_arcs({720.0}), 99.0), 1e-6);  // a helix of two turns
}

TEST(HeadingLead, AnArcInPiecesWeighsAsTheWholeArc) {
  // Three pieces of 50 deg (17.5 m each, 52.4 m together): none. Two of them (34.9 m): the
  // fade's tail. A single piece alone: whole.
  const double turn_rad = 0.8 / 20.0;
  DOUBLES_EQUAL(turn_rad, lead_at(line_then_arcs({50.0}), 99.0), 1e-4);
  DOUBLES_EQUAL(turn_rad * (2.0 - 2.0 * 20.0 * 50.0 * kPi / 180.0 / kLeadArcFullM),
                lead_at(line_then_arcs({50.0, 50.0}), 99.0), 1e-4);
  DOUBLES_EQUAL(0.0, lead_at(line_then_arcs({50.0, 50.0, 50.0}), 99.0), 1e-6);
}

TEST(HeadingLead, ThePiecesBehindCountToo) {
  // Pieces of 50, 50 and 20 deg: 41.9 m, nothing. On the second piece, what lies ahead of
  // the vehicle alone (24.4 m) would weigh 0.64: a lead of 0.058 rad.
  const std::vector<PathSegment> path = line_then_arcs({50.0, 50.0, 20.0});
  GuidanceConfig config;
  config.heading_lead_s = R(1);
  Guidance g;
  CHECK(g.configure(config) == GuidanceError::kOk);
  CHECK(g.set_path(path) == GuidanceError::kOk);
  const GuidanceOutput out = fly_to_bearing(g, -20.0);
  LONGS_EQUAL(2, out.segment_index);
  DOUBLES_EQUAL(0.0, double(out.heading_lead_rad), 1e-6);
}

TEST(HeadingLead, APathContinuedOnAnArcKeepsThePiecesItDropped) {
  // The same flight; then the path continues from the piece being flown (as the node's
  // window moves on): the pieces it drops still make the arc long.
  std::vector<PathSegment> path = line_then_arcs({50.0, 50.0, 20.0});
  GuidanceConfig config;
  config.heading_lead_s = R(1);
  Guidance g;
  CHECK(g.configure(config) == GuidanceError::kOk);
  CHECK(g.set_path(path) == GuidanceError::kOk);
  (void)fly_to_bearing(g, -20.0);
  Real dropped_m = R(0);
  CHECK(g.continue_path(std::span<const PathSegment>(path).subspan(2), dropped_m) ==
        GuidanceError::kOk);
  const GuidanceOutput out = fly_to_bearing(g, -19.0);
  LONGS_EQUAL(0, out.segment_index);
  DOUBLES_EQUAL(0.0, double(out.heading_lead_rad), 1e-6);
  // A new path starts afresh: the same pieces alone are short enough to count (24.4 m).
  CHECK(g.set_path(std::span<const PathSegment>(path).subspan(2)) == GuidanceError::kOk);
  DOUBLES_EQUAL(1.8 / 20.0 * (2.0 - 20.0 * 70.0 * kPi / 180.0 / kLeadArcFullM),
                double(g.update(on_the_arcs_at(-39.0), R(0.1)).heading_lead_rad), 2e-3);
}

TEST(HeadingLead, TheGapBeforeThePathsFirstArcIsTakenOffTheWindow) {
  // The path starts with the 40 deg arc at (100, 0): from 1 m before it, 0.8 m of the 1.8 m
  // ahead lie on it (0.796 m: off the circle the progress rate is R / rho of the speed);
  // from 50 m before it, none.
  std::vector<PathSegment> path = line_then_arcs({40.0});
  path.erase(path.begin());
  DOUBLES_EQUAL(0.8 / 20.0, lead_at(path, 99.0), 5e-4);
  DOUBLES_EQUAL(0.0, lead_at(path, 50.0), 1e-6);
}

TEST(HeadingLead, NotWithAlosWhoseProgressRateIsThroughTheWater) {
  GuidanceConfig config;
  config.heading_lead_s = R(1);
  use_law(config, GuidanceLaw::kAlos);
  Guidance g;
  CHECK(g.configure(config) == GuidanceError::kOk);
  CHECK(g.set_path(line_then_arcs({40.0})) == GuidanceError::kOk);
  DOUBLES_EQUAL(0.0, double(g.update(heading_north_at(99.0), R(0.1)).heading_lead_rad), 0.0);
}

TEST(HeadingLead, AtMostAQuarterTurn) {
  // A 300 deg arc of 1 m (5.2 m: short) with a 10 s lead: 5.2 rad of turn ahead, pi/2 led.
  ArcSpec spec;
  spec.centre_north_m = R(100);
  spec.centre_east_m = R(1);
  spec.radius_m = R(1);
  spec.start_bearing_rad = R(-kPi / 2.0);
  spec.sweep_rad = R(300.0 * kPi / 180.0);
  spec.depth_m = R(10);
  const std::vector<PathSegment> path{line(0, 0, 100, 0), make_arc(spec).segment};
  DOUBLES_EQUAL(kPi / 2.0, lead_at(path, 99.9, 10.0), 1e-5);
}

TEST(HeadingLead, OnlyATurnNearTheRateLimitIsLed) {
  // 1.8 m/s on a 20 m arc: 0.09 rad/s. Against a limit of 0.1 rad/s that is 0.9 of it, half
  // way from kLeadRateFrom (0.8) to the limit; at 0.1125 rad/s it is 0.8: none; at or above
  // the limit, whole.
  const std::vector<PathSegment> path = line_then_arcs({40.0});
  const double turn_rad = 0.8 / 20.0;
  DOUBLES_EQUAL(0.5 * turn_rad, lead_at(path, 99.0, 1.0, 0.1), 1e-4);
  DOUBLES_EQUAL(0.0, lead_at(path, 99.0, 1.0, 0.1125), 1e-5);
  DOUBLES_EQUAL(turn_rad, lead_at(path, 99.0, 1.0, 0.09), 1e-4);
  DOUBLES_EQUAL(turn_rad, lead_at(path, 99.0, 1.0, 0.05), 1e-4);
}

TEST(HeadingLead, ANegativeOrNonFiniteLeadIsRefused) {
  GuidanceConfig config;
  config.heading_lead_s = R(-0.1);
  CHECK(validate(config) == GuidanceError::kBadTurnPreview);
  config.heading_lead_s = std::numeric_limits<float>::quiet_NaN();
  CHECK(validate(config) == GuidanceError::kBadTurnPreview);
  config.heading_lead_s = R(1.25);
  CHECK(validate(config) == GuidanceError::kOk);
  DOUBLES_EQUAL(0.0, double(GuidanceConfig{}.heading_lead_s), 0.0);  // the paper's: none
}
