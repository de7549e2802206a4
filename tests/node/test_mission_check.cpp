// The node's mission check: the paper's spiral and the lawnmower pass and convert to the
// core's segments; each limit refuses just beyond it (and passes just within), naming the
// segment at fault.
#include <CppUTest/TestHarness.h>

#include <climits>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <random>
#include <string>

#include "firmware/core/guidance/corner_rounding.hpp"
#include "firmware/core/guidance/paper_mission.hpp"
#include "firmware/node/mission_check.hpp"
#include "firmware/node/mission_window.hpp"
#include "tests/support/real_value.hpp"

using namespace auv::node;
using namespace auv::protocol::mission;
namespace g = auv::core::guidance;
using auv::test::real;
using auv::test::value;

namespace {

constexpr double kPi = 3.14159265358979323846;

std::int32_t cm(double metres) {
  return static_cast<std::int32_t>(std::lround(metres * 100.0));
}

WireSegment line(double n0, double e0, double d0, double n1, double e1, double d1) {
  WireSegment s;
  s.kind = SegmentKind::kLine;
  s.north0_cm = cm(n0), s.east0_cm = cm(e0), s.down0_cm = cm(d0);
  s.north1_cm = cm(n1), s.east1_cm = cm(e1), s.down1_cm = cm(d1);
  return s;
}

WireSegment arc(double cn, double ce, double radius, double bearing_deg, double sweep_deg,
                bool clockwise, double depth, double per_turn = 0.0) {
  WireSegment s;
  s.kind = clockwise ? SegmentKind::kArcClockwise : SegmentKind::kArcCounterClockwise;
  s.centre_north_cm = cm(cn), s.centre_east_cm = cm(ce);
  s.radius_cm = static_cast<std::uint32_t>(cm(radius));
  s.start_bearing_urad = static_cast<std::int32_t>(std::lround(bearing_deg * kPi / 180.0 * 1e6));
  s.sweep_urad = static_cast<std::uint32_t>(std::lround(sweep_deg * kPi / 180.0 * 1e6));
  s.start_down_cm = cm(depth);
  s.down_per_turn_cm = cm(per_turn);
  return s;
}

WireMission mission_of(std::initializer_list<WireSegment> segments, double speed_mps = 1.8,
                       double max_depth_m = 50.0) {
  WireMission m;
  m.id = 7;
  m.speed_mmps = static_cast<std::uint16_t>(std::lround(speed_mps * 1000.0));
  m.max_depth_cm = static_cast<std::uint16_t>(cm(max_depth_m));
  for (const WireSegment& s : segments) {
    m.segments[m.count++] = s;
  }
  return m;
}

/// The paper's spiral: helix about the origin, R = 30 m, three turns, 10 m per turn.
WireMission paper_spiral() {
  const g::HelixSpec h = g::paper_spiral_spec();
  const double bearing_deg = value(h.start_bearing_rad) * 180.0 / kPi;
  return mission_of(
      {arc(value(h.centre_north_m), value(h.centre_east_m), value(h.radius_m), bearing_deg,
           value(h.turns) * 360.0, h.direction == g::TurnDirection::kClockwise,
           value(h.start_depth_m), value(h.depth_change_per_turn_m))});
}

/// The lawnmower scenario: three 150 m legs joined by 25 m half circles at 10 m.
WireMission lawnmower() {
  return mission_of({line(0, 0, 10, 150, 0, 10), arc(150, 25, 25, 270, 180, true, 10),
                     line(150, 50, 10, 0, 50, 10), arc(0, 75, 25, 270, 180, false, 10),
                     line(0, 100, 10, 150, 100, 10)});
}

void check_refused(const WireMission& m, MissionResult expected, std::uint8_t index,
                   const MissionLimits& limits = MissionLimits{}) {
  const DecodeResult r = check_mission(m, limits);
  STRCMP_EQUAL(std::string(to_string(expected)).c_str(), std::string(to_string(r.result)).c_str());
  LONGS_EQUAL(index, r.index);
}

}  // namespace

TEST_GROUP(MissionCheck){};

TEST(MissionCheck, ThePaperSpiralPassesAndConvertsToTheCoresHelix) {
  const WireMission m = paper_spiral();
  CHECK(check_mission(m, MissionLimits{}).result == MissionResult::kOk);
  g::Path<g::kMaxPathSegments> path;
  CHECK(to_path(m, path));
  LONGS_EQUAL(1, path.size());
  const g::PathSegment expected = g::make_paper_spiral().segment;
  const g::PathSegment& got = path.segments()[0];
  DOUBLES_EQUAL(value(expected.arc.radius_m), value(got.arc.radius_m), 1e-4);
  DOUBLES_EQUAL(value(expected.arc.sweep_rad), value(got.arc.sweep_rad), 1e-5);
  DOUBLES_EQUAL(value(expected.arc.start_bearing_rad), value(got.arc.start_bearing_rad), 1e-5);
  DOUBLES_EQUAL(value(expected.arc.depth_change_per_turn_m), value(got.arc.depth_change_per_turn_m),
                1e-4);
}

TEST(MissionCheck, TheLawnmowerPasses) {
  const WireMission m = lawnmower();
  const DecodeResult r = check_mission(m, MissionLimits{});
  STRCMP_EQUAL("ok", std::string(to_string(r.result)).c_str());
  g::Path<g::kMaxPathSegments> path;
  CHECK(to_path(m, path));
  LONGS_EQUAL(5, path.size());
}

TEST(MissionCheck, SegmentsMustJoinWithinHalfAMetre) {
  CHECK(check_mission(mission_of({line(0, 0, 10, 100, 0, 10), line(100.4, 0, 10, 200, 0, 10)}),
                      MissionLimits{})
            .result == MissionResult::kOk);
  check_refused(mission_of({line(0, 0, 10, 100, 0, 10), line(100.6, 0, 10, 200, 0, 10)}),
                MissionResult::kGap, 1);
  // In depth too: 3-D.
  check_refused(mission_of({line(0, 0, 10, 100, 0, 10), line(100, 0, 10.6, 200, 0, 10.6)}),
                MissionResult::kGap, 1);
}

TEST(MissionCheck, TurnsTighterThanTheVehicleAreRefused) {
  CHECK(check_mission(mission_of({arc(0, 0, 20, 0, 90, true, 10)}, 1.8), MissionLimits{}).result ==
        MissionResult::kOk);
  check_refused(mission_of({arc(0, 0, 19.9, 0, 90, true, 10)}, 1.8), MissionResult::kTooTight, 0);
  // 25 m at 2.3 m/s is 0.092 rad/s.
  check_refused(mission_of({line(0, -10, 10, 0, 0, 10), arc(-25, 0, 25, 0, 90, true, 10)}, 2.3),
                MissionResult::kTooTight, 1);
}

TEST(MissionCheck, SlopesSteeperThanTheVehicleHoldsAreRefused) {
  // tan(20 deg) = 0.364: 36 m down over 100 m passes, 37 m does not.
  CHECK(check_mission(mission_of({line(0, 0, 5, 100, 0, 41)}, 1.8, 100), MissionLimits{}).result ==
        MissionResult::kOk);
  check_refused(mission_of({line(0, 0, 5, 100, 0, 42)}, 1.8, 100), MissionResult::kTooSteep, 0);
  // A helix of 30 m radius: 2 pi 30 tan(20 deg) = 68.6 m per turn at most.
  check_refused(mission_of({arc(0, 0, 30, 0, 90, true, 5, 70)}, 1.8, 100), MissionResult::kTooSteep,
                0);
}

TEST(MissionCheck, DepthsOutsideTheLimitsAreRefused) {
  check_refused(mission_of({line(0, 0, 0.2, 100, 0, 1)}), MissionResult::kDepthOutOfRange, 0);
  // Deeper than the mission's own limit (50 m here), and than the vehicle's 100 m.
  check_refused(mission_of({line(0, 0, 45, 100, 0, 51)}), MissionResult::kDepthOutOfRange, 0);
  check_refused(mission_of({line(0, 0, 95, 100, 0, 101)}, 1.8, 200),
                MissionResult::kDepthOutOfRange, 0);
  // A helix that ends too deep: 3 turns of 10 m from 25 m is 55 m.
  check_refused(mission_of({arc(0, 0, 30, 0, 1080, true, 25, 10)}), MissionResult::kDepthOutOfRange,
                0);
}

TEST(MissionCheck, PositionsBeyondTheSurveyRangeAreRefused) {
  // +-1,000 km of the mission's origin, north and east, each end of a line: the window and
  // NAV_ORIGIN carry it (mission_window.hpp), the wire's s32 cm far more.
  CHECK(check_mission(mission_of({line(999900, 0, 10, 1000000, 0, 10)}), MissionLimits{}).result ==
        MissionResult::kOk);
  CHECK(
      check_mission(mission_of({line(0, -999900, 10, 0, -1000000, 10)}), MissionLimits{}).result ==
      MissionResult::kOk);
  check_refused(mission_of({line(999950, 0, 10, 1000000.01, 0, 10)}),
                MissionResult::kPositionOutOfRange, 0);
  check_refused(mission_of({line(0, -1000000.01, 10, 0, -999950, 10)}),
                MissionResult::kPositionOutOfRange, 0);
  // An arc whose centre is inside but whose circle reaches beyond.
  check_refused(mission_of({arc(0, 999990, 30, 0, 90, true, 10)}),
                MissionResult::kPositionOutOfRange, 0);
  // An arc of more than 5 km radius: its centre would lie beyond the window's reach.
  CHECK(check_mission(mission_of({arc(0, 0, 5000, 0, 10, true, 10)}), MissionLimits{}).result ==
        MissionResult::kOk);
  check_refused(mission_of({arc(0, 0, 5000.01, 0, 10, true, 10)}),
                MissionResult::kPositionOutOfRange, 0);
}

TEST(MissionCheck, AMissionLongerThanTelemetryCountsIsRefused) {
  // TLM_GUIDANCE's progress reaches 1,341 km: 1,000 km out and 400 km back are refused.
  WireMission m =
      mission_of({line(-900000, 0, 10, 100000, 0, 10), line(100000, 0, 10, 100000, 100, 10),
                  line(100000, 100, 10, -300000, 100, 10)});
  check_refused(m, MissionResult::kPositionOutOfRange, 2);
  m.count = 2;  // 1,000.1 km
  CHECK(check_mission(m, MissionLimits{}).result == MissionResult::kOk);
}

TEST(MissionCheck, SpeedsBeyondTheVehicleAreRefused) {
  check_refused(mission_of({line(0, 0, 10, 100, 0, 10)}, 0.4), MissionResult::kBadSpeed, kNoIndex);
  check_refused(mission_of({line(0, 0, 10, 100, 0, 10)}, 2.6), MissionResult::kBadSpeed, kNoIndex);
}

TEST(MissionCheck, SegmentsOfNoLengthAreRefused) {
  check_refused(mission_of({line(0, 0, 10, 100, 0, 10), line(100, 0, 10, 100, 0, 12)}),
                MissionResult::kDegenerate, 1);
  check_refused(mission_of({arc(0, 0, 30, 0, 0, true, 10)}), MissionResult::kDegenerate, 0);
  check_refused(mission_of({arc(0, 0, 0, 0, 90, true, 10)}), MissionResult::kDegenerate, 0);
}

TEST(MissionCheck, CountsBeyondTheStoreAreRefused) {
  WireMission none = lawnmower();
  none.count = 0;
  check_refused(none, MissionResult::kNoSegments, kNoIndex);
  WireMission many = lawnmower();
  many.count = static_cast<std::uint8_t>(g::kMaxPathSegments + 1);
  check_refused(many, MissionResult::kTooManySegments, kNoIndex);
}

TEST(MissionCheck, WithCornersRoundedEachLegMustHoldItsCornersTangents) {
  // Two 90 deg corners 30 m apart: 20 m corners need 40 m of the middle leg; 15 m ones all
  // of its 30 m, which leaves nothing of the 1 cm the check keeps to spare (the core's own
  // check has 1 mm of slack in another frame: WhatTheCheckAcceptsTheCoresCornersHoldToo);
  // 14.99 m ones leave 2 cm.
  const WireMission m = mission_of(
      {line(0, 0, 10, 100, 0, 10), line(100, 0, 10, 100, 30, 10), line(100, 30, 10, 0, 30, 10)});
  CHECK(check_mission(m, MissionLimits{}).result == MissionResult::kOk);  // not rounded: kinks
  MissionLimits rounded;
  rounded.corner_radius_m = real(20.0);
  check_refused(m, MissionResult::kCornerTooTight, 1, rounded);
  rounded.corner_radius_m = real(15.0);
  check_refused(m, MissionResult::kCornerTooTight, 1, rounded);
  rounded.corner_radius_m = real(14.99);
  CHECK(check_mission(m, rounded).result == MissionResult::kOk);
}

TEST(MissionCheck, TheFirstFaultIsTheAnswer) {
  // Segment 1 does not join and segment 2 is too tight: the gap is reported.
  check_refused(mission_of({line(0, 0, 10, 100, 0, 10), line(101, 0, 10, 200, 0, 10),
                            arc(200, 10, 10, 270, 90, true, 10)}),
                MissionResult::kGap, 1);
}

TEST(MissionCheck, ALongRunOfLegsWithoutAStraightPartIsRefused) {
  // 15 m corners of 90 deg take 15 m of each 30.5 m leg at both ends: 0.5 m of straight,
  // too little to split, so no window may start inside them (mission_window.hpp). Twelve
  // such legs in a row are flown; the thirteenth is refused, naming it.
  MissionLimits rounded;
  rounded.corner_radius_m = real(15.0);
  const auto staircase = [](int legs) {
    WireMission m = mission_of({line(0, 0, 10, 5000, 0, 10)});
    double n = 5000.0, e = 0.0;
    for (int i = 0; i < legs; ++i) {
      const double n1 = i % 2 == 0 ? n : n + 30.5, e1 = i % 2 == 0 ? e + 30.5 : e;
      m.segments[m.count++] = line(n, e, 10, n1, e1, 10);
      n = n1, e = e1;
    }
    m.segments[m.count++] = line(n, e, 10, n + 5000.0, e, 10);
    return m;
  };
  CHECK(check_mission(staircase(12), rounded).result == MissionResult::kOk);
  check_refused(staircase(13), MissionResult::kCornerTooTight, 13, rounded);
  CHECK(check_mission(staircase(13), MissionLimits{}).result == MissionResult::kOk);  // kinks
}

TEST(MissionCheck, CornersBetweenSurveyLinesAreCheckedWhateverTheirLength) {
  // 100 km legs (beyond the fixed build's Q15.16 in any frame but one at the corner): a
  // 90 deg corner of 15 m passes, and a 20 m leg between two such corners cannot hold their
  // 2 x 15 m of tangent.
  MissionLimits rounded;
  rounded.corner_radius_m = real(15.0);
  CHECK(check_mission(
            mission_of({line(0, 0, 10, 100000, 0, 10), line(100000, 0, 10, 100000, 100000, 10)}),
            rounded)
            .result == MissionResult::kOk);
  check_refused(mission_of({line(0, 0, 10, 100000, 0, 10), line(100000, 0, 10, 100000, 20, 10),
                            line(100000, 20, 10, 0, 20, 10)}),
                MissionResult::kCornerTooTight, 1, rounded);
  CHECK(
      check_mission(mission_of({line(0, 0, 10, 100000, 0, 10), line(100000, 0, 10, 100000, 31, 10),
                                line(100000, 31, 10, 0, 31, 10)}),
                    rounded)
          .result == MissionResult::kOk);
}

TEST(MissionCheck, ALineSeenNearItsEndKeepsItsDirection) {
  // near_end: the fixed build moves a long line's far end to 10 km from the kept one, along
  // it; the float build keeps the line whole. Either way the direction is the line's.
  const WireSegment s = line(-400000, 123456, 10, 600000, -654321, 60);
  for (const bool keep_end : {false, true}) {
    const WireSegment near = near_end(s, keep_end);
    const double dn = near.north1_cm - near.north0_cm;
    const double de = near.east1_cm - near.east0_cm;
    const double dd = near.down1_cm - near.down0_cm;
    const double full_dn = s.north1_cm - s.north0_cm;
    const double full_de = s.east1_cm - s.east0_cm;
    const double full_dd = s.down1_cm - s.down0_cm;
    DOUBLES_EQUAL(std::atan2(full_de, full_dn), std::atan2(de, dn), 1e-6);
    DOUBLES_EQUAL(full_dd / std::hypot(full_dn, full_de), dd / std::hypot(dn, de), 1e-5);
    // The kept end is the line's own.
    LONGS_EQUAL(keep_end ? s.north1_cm : s.north0_cm, keep_end ? near.north1_cm : near.north0_cm);
    LONGS_EQUAL(keep_end ? s.east1_cm : s.east0_cm, keep_end ? near.east1_cm : near.east0_cm);
#if defined(AUV_CORE_FIXED)
    DOUBLES_EQUAL(1.0e6, std::hypot(dn, de), 1.0);  // 10 km, to the cm
#else
    DOUBLES_EQUAL(std::hypot(full_dn, full_de), std::hypot(dn, de), 0.0);
#endif
  }
  LONGS_EQUAL(1'000'000'000 + 0, line_length_mm(line(0, 0, 10, 1000000, 0, 10)));
  LONGS_EQUAL(5000, line_length_mm(line(0, 0, 10, 3, 4, 10)));
}

TEST(MissionCheck, WhatTheCheckAcceptsTheCoresCornersHoldToo) {
  // Three legs whose middle one is within -2 / +5 cm of its two corners' tangents (R = 40 m):
  // whatever the check accepts, the core's own corner check (check_corners, on the window's
  // pieces, in its frame and rounding) must accept too, or the vehicle would find out in
  // flight. The check keeps 1 cm to spare for that.
  MissionLimits rounded;
  rounded.corner_radius_m = real(40.0);
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> turn_deg(20.0, 120.0);
  std::uniform_real_distribution<double> slack_m(-0.02, 0.05);
  int accepted = 0;
  int refused_by_core = 0;
  for (int k = 0; k < 2000; ++k) {
    const double a1 = turn_deg(rng) * kPi / 180.0;
    const double a2 = turn_deg(rng) * kPi / 180.0;
    const double tangents_m = 40.0 * (std::tan(a1 / 2.0) + std::tan(a2 / 2.0));
    const double middle_m = tangents_m + slack_m(rng);
    const double n1 = 500.0, e1 = 0.0;
    const double n2 = n1 + middle_m * std::cos(a1), e2 = e1 + middle_m * std::sin(a1);
    const double n3 = n2 + 500.0 * std::cos(a1 + a2), e3 = e2 + 500.0 * std::sin(a1 + a2);
    const WireMission m = mission_of(
        {line(0, 0, 10, n1, e1, 10), line(n1, e1, 10, n2, e2, 10), line(n2, e2, 10, n3, e3, 10)});
    if (check_mission(m, rounded).result != MissionResult::kOk) {
      continue;
    }
    ++accepted;
    MissionWindow window;
    CHECK(window.start({m.segments.data(), m.count}, rounded.corner_radius_m, GridOrigin{}) ==
          WindowResult::kOk);
    refused_by_core +=
        g::check_corners(window.pieces(), rounded.corner_radius_m).error == g::CornerError::kOk ? 0
                                                                                                : 1;
  }
  CHECK(accepted > 500 && accepted < 1800);  // the test sees both sides of the boundary
  LONGS_EQUAL(0, refused_by_core);
}

TEST(MissionCheck, ACornerWhoseTangentIsBeyondAWindowsReachIsRefused) {
  // 179.7 deg between two long legs with 200 m corners: the tangent is 80 km (beyond the
  // window's 16 km, and the fixed build's Real).
  MissionLimits rounded;
  rounded.corner_radius_m = real(200.0);
  check_refused(mission_of({line(0, 0, 10, 40000, 0, 10), line(40000, 0, 10, 0, 200, 10)}),
                MissionResult::kCornerTooTight, 0, rounded);
}

TEST(MissionCheck, TheNextSegmentsPositionsAreCheckedBeforeItsCornerIsComputed) {
  // Segment 1 at the ends of int32 (beyond the survey range): refused for its positions,
  // and nothing overflows on the way (UBSan watches the host-asan run).
  MissionLimits rounded;
  rounded.corner_radius_m = real(15.0);
  WireMission m = mission_of({line(0, 0, 10, 100, 0, 10), line(100, 0, 10, 200, 0, 10)});
  m.segments[1].north0_cm = 10000;
  m.segments[1].north1_cm = INT32_MAX;
  m.segments[1].east1_cm = INT32_MIN + 1;
  check_refused(m, MissionResult::kPositionOutOfRange, 1, rounded);
}

namespace {

struct EdgeCount {
  int accepted = 0;
  int refused_by_core = 0;
};

// Three legs a, b, c from a point `base_m` of the survey range: turns t1 (a to b) and t2 (b to
// c) [rad], b `slack_m` longer than the two corners' tangents at radius r. Checked, and if
// accepted, the window built at the grid point nearest the start and its pieces given to the
// core's own corner check.
void check_against_core(double base_n, double base_e, double heading, double lead_m, double t1,
                        double t2, double r, double slack_m, EdgeCount& count) {
  const double tangents_m = r * (std::tan(std::fabs(t1) / 2.0) + std::tan(std::fabs(t2) / 2.0));
  const double b_m = std::fmax(tangents_m + slack_m, 0.5);
  const double n1 = base_n + lead_m * std::cos(heading), e1 = base_e + lead_m * std::sin(heading);
  const double h2 = heading + t1, h3 = heading + t1 + t2;
  const double n2 = n1 + b_m * std::cos(h2), e2 = e1 + b_m * std::sin(h2);
  const double n3 = n2 + 6000.0 * std::cos(h3), e3 = e2 + 6000.0 * std::sin(h3);
  const WireMission m = mission_of({line(base_n, base_e, 10, n1, e1, 10),
                                    line(n1, e1, 10, n2, e2, 10), line(n2, e2, 10, n3, e3, 10)});
  MissionLimits limits;
  limits.corner_radius_m = real(r);
  if (check_mission(m, limits).result != MissionResult::kOk) {
    return;
  }
  ++count.accepted;
  MissionWindow window;
  const GridOrigin origin{static_cast<std::int32_t>(std::lround(base_n / 1000.0)),
                          static_cast<std::int32_t>(std::lround(base_e / 1000.0))};
  if (window.start({m.segments.data(), m.count}, limits.corner_radius_m, origin) !=
          WindowResult::kOk ||
      g::check_corners(window.pieces(), limits.corner_radius_m).error != g::CornerError::kOk) {
    ++count.refused_by_core;
  }
}

}  // namespace

TEST(MissionCheck, WhatTheCheckAcceptsTheCoreAcceptsAtTheEdges) {
  // Where the check and the core could part: a turn within 0.02 deg of the 1 deg at which
  // corners are rounded (the window's pieces, rounded to 1 mm, may tip it over), and sharp
  // turns of 140-178 deg, whose tangent moves metres for a 1e-5 rad slip of a direction;
  // radii 10-200 m, middle legs from 3 cm short of their tangents to 5 cm over (the sharp
  // ones to 8 m over: their margin grows with the tangent's sensitivity), anywhere in the
  // survey range.
  std::mt19937 rng(2412);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  constexpr double kDeg = kPi / 180.0;
  EdgeCount near_threshold;
  EdgeCount sharp;
  for (int k = 0; k < 4000; ++k) {
    const double base_n = (unit(rng) - 0.5) * 1.6e6, base_e = (unit(rng) - 0.5) * 1.6e6;
    const double heading = unit(rng) * 2.0 * kPi;
    const double lead_m = 200.0 + 9000.0 * unit(rng);
    const double r = 10.0 + 190.0 * unit(rng);
    const double slack = -0.03 + 0.08 * unit(rng);
    const double sign = unit(rng) < 0.5 ? -1.0 : 1.0;
    check_against_core(base_n, base_e, heading, lead_m, sign * (0.98 + 0.04 * unit(rng)) * kDeg,
                       (20.0 + 150.0 * unit(rng)) * kDeg, r, slack, near_threshold);
    check_against_core(base_n, base_e, heading, lead_m, sign * (140.0 + 39.0 * unit(rng)) * kDeg,
                       -sign * (1.0 + 178.0 * unit(rng)) * kDeg, r,
                       -0.03 + (unit(rng) < 0.5 ? 0.08 : 8.0) * unit(rng), sharp);
  }
  std::printf("\n  edges: near 1 deg %d accepted, %d refused by the core; sharp %d, %d\n",
              near_threshold.accepted, near_threshold.refused_by_core, sharp.accepted,
              sharp.refused_by_core);
  CHECK(near_threshold.accepted > 300);
  CHECK(sharp.accepted > 200);
  LONGS_EQUAL(0, near_threshold.refused_by_core);
  LONGS_EQUAL(0, sharp.refused_by_core);
}

TEST(MissionCheck, ACornerWhoseTangentNoWindowHoldsIsRefused) {
  // 200 m corners between 30 km legs: a turn of 177.8 deg has a tangent of 10.4 km (no window
  // of 24 km holds both sides and the next piece: the flight would strand), 176 deg 5.7 km.
  MissionLimits rounded;
  rounded.corner_radius_m = real(200.0);
  const auto reversal = [](double turn_deg) {
    const double h = turn_deg * kPi / 180.0;
    return mission_of({line(0, 0, 10, 30000, 0, 10),
                       line(30000, 0, 10, 30000 + 30000 * std::cos(h), 30000 * std::sin(h), 10)});
  };
  check_refused(reversal(177.8), MissionResult::kCornerTooTight, 0, rounded);
  check_refused(reversal(176.0), MissionResult::kCornerTooTight, 0, rounded);
  CHECK(check_mission(reversal(174.0), rounded).result == MissionResult::kOk);  // 3.8 km
}
