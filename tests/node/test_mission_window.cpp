// The survey range's window (mission_window.hpp): pieces that join exactly and continue, a
// windowed mission flown as the whole mission is, and a 150 km survey reaching 100 km from
// its origin with every coordinate the core sees within reach. The guidance flies a point
// vehicle (its heading is the reference, at a set speed, in a current): what is tested is
// the path the core is given, not the vehicle.
#include <CppUTest/TestHarness.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "firmware/core/guidance/guidance.hpp"
#include "firmware/node/mission_check.hpp"
#include "firmware/node/mission_window.hpp"
#include "tests/support/real_value.hpp"

using namespace auv::node;
using namespace auv::protocol::mission;
namespace g = auv::core::guidance;
using auv::core::Real;
using auv::test::real;
using auv::test::value;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDt = 0.1;
constexpr Real kCornerRadiusM = real(15.0);

std::int32_t cm(double metres) {
  return static_cast<std::int32_t>(std::lround(metres * 100.0));
}

WireSegment line(double n0, double e0, double n1, double e1, double d0 = 5, double d1 = 5) {
  WireSegment s;
  s.kind = SegmentKind::kLine;
  s.north0_cm = cm(n0), s.east0_cm = cm(e0), s.down0_cm = cm(d0);
  s.north1_cm = cm(n1), s.east1_cm = cm(e1), s.down1_cm = cm(d1);
  return s;
}

WireSegment half_circle(double cn, double ce, double radius, double bearing_deg, double depth) {
  WireSegment s;
  s.kind = SegmentKind::kArcClockwise;
  s.centre_north_cm = cm(cn), s.centre_east_cm = cm(ce);
  s.radius_cm = static_cast<std::uint32_t>(cm(radius));
  s.start_bearing_urad = static_cast<std::int32_t>(std::lround(bearing_deg * kPi / 180.0 * 1e6));
  s.sweep_urad = static_cast<std::uint32_t>(std::lround(kPi * 1e6));
  s.start_down_cm = cm(depth);
  return s;
}

g::GuidanceConfig config() {
  g::GuidanceConfig c;
  g::use_law(c, g::GuidanceLaw::kIlos);
  c.position_filter_rps = real(0.2);
  c.corner_radius_m = kCornerRadiusM;
  return c;
}

/// A point vehicle in mission coordinates (double): its heading is the guidance's reference.
struct PointVehicle {
  double north_m = -15.0;
  double east_m = 6.0;
  double heading_rad = 0.2;
  double speed_mps = 1.5;
  double current_east_mps = 0.25;

  [[nodiscard]] g::GuidanceInputs inputs(GridOrigin origin) const {
    g::GuidanceInputs in;
    in.position = {real(north_m - origin.north_km * 1000.0), real(east_m - origin.east_km * 1000.0),
                   real(5.0)};
    in.heading_rad = real(heading_rad);
    in.ground_north_mps = real(speed_mps * std::cos(heading_rad));
    in.ground_east_mps = real(speed_mps * std::sin(heading_rad) + current_east_mps);
    in.surge_mps = real(speed_mps);
    return in;
  }
  void move(const g::GuidanceOutput& out) {
    heading_rad = value(out.heading_ref_rad);
    north_m += kDt * speed_mps * std::cos(heading_rad);
    east_m += kDt * (speed_mps * std::sin(heading_rad) + current_east_mps);
  }
};

/// The grid point nearest the vehicle once it is more than 1.5 km from the origin in
/// north or east (the navigation's side of docs/protocol.md "Survey range").
GridOrigin follow(GridOrigin origin, double north_m, double east_m) {
  if (std::fabs(north_m - origin.north_km * 1000.0) <= 1500.0 &&
      std::fabs(east_m - origin.east_km * 1000.0) <= 1500.0) {
    return origin;
  }
  return GridOrigin{static_cast<std::int32_t>(std::lround(north_m / 1000.0)),
                    static_cast<std::int32_t>(std::lround(east_m / 1000.0))};
}

/// What the node does around the core: the window, the origin, moving on.
struct WindowedFlight {
  MissionWindow window;
  g::Guidance guidance;
  int moves = 0;
  int origin_moves = 0;
  double progress_m = 0.0;  ///< the mission's, at the last step
  bool complete = false;
  float widest_coordinate_m = 0.0f;  ///< of any piece the core was given

  void start(std::span<const WireSegment> mission) {
    CHECK(window.start(mission, kCornerRadiusM, GridOrigin{}) == WindowResult::kOk);
    CHECK(guidance.configure(config()) == g::GuidanceError::kOk);
    CHECK(guidance.set_path(window.pieces()) == g::GuidanceError::kOk);
    note_reach();
  }
  g::GuidanceOutput step(const PointVehicle& vehicle) {
    const GridOrigin origin = follow(window.origin(), vehicle.north_m, vehicle.east_m);
    if (!(origin == window.origin())) {
      std::int32_t north_m = 0;
      std::int32_t east_m = 0;
      CHECK_TRUE(window.move_origin(origin, north_m, east_m));
      guidance.shift_origin(north_m, east_m);
      ++origin_moves;
    }
    const g::GuidanceOutput out = guidance.update(vehicle.inputs(window.origin()), real(kDt));
    CHECK(out.status == g::GuidanceStatus::kOk);
    // The mission's progress and completion as of this step, before the window moves on.
    progress_m = static_cast<double>(window.progress_offset_mm()) * 1e-3 + value(out.progress_m);
    complete = out.complete && window.at_end();
    if (window.move_on(out.segment_index)) {
      Real dropped_m = real(0.0);
      const g::GuidanceError moved = guidance.continue_path(window.pieces(), dropped_m);
      CHECK(moved == g::GuidanceError::kOk);
      window.moved_on(dropped_m);
      ++moves;
      note_reach();
    }
    return out;
  }
  void note_reach() {
    for (const g::PathSegment& s : window.pieces()) {
      const g::NedPoint a = g::segment_start(s);
      const g::NedPoint b = g::segment_end(s);
      // In float, as before the fixed build: aarch64's g++ 12 vectorises a double fmax
      // reduction here into an internal compiler error (tree-vect-loop.cc:7457).
      for (const Real v : {a.north_m, a.east_m, b.north_m, b.east_m}) {
        widest_coordinate_m =
            std::fmax(widest_coordinate_m, std::fabs(static_cast<float>(value(v))));
      }
    }
  }
};

}  // namespace

TEST_GROUP(MissionWindow){};

TEST(MissionWindow, LinesSplitAtExactPointsThatContinueAndArcsBySweep) {
  const std::array<WireSegment, 2> mission{line(0, 0, 7000, 300),
                                           half_circle(7000, 1300, 1000, 270, 5)};
  MissionWindow window;
  CHECK(window.start(mission, kCornerRadiusM, GridOrigin{}) == WindowResult::kOk);
  // 7,006 m of line in four pieces, 3,142 m of arc in two: all six within the window.
  const auto pieces = window.pieces();
  LONGS_EQUAL(6, pieces.size());
  CHECK_TRUE(window.at_end());
  for (std::size_t i = 0; i + 1 < pieces.size(); ++i) {
    const g::NedPoint end = g::segment_end(pieces[i]);
    const g::NedPoint start = g::segment_start(pieces[i + 1]);
    DOUBLES_EQUAL(value(end.north_m), value(start.north_m),
                  i < 3 ? 0.0 : 2e-3);  // exact within a line
    DOUBLES_EQUAL(value(end.east_m), value(start.east_m), i < 3 ? 0.0 : 2e-3);
    CHECK_TRUE(value(g::segment_length_m(pieces[i])) <= value(MissionWindow::kMaxPieceM) + 1.0);
    CHECK_TRUE(i == 3 || g::continues(pieces[i], pieces[i + 1]));
  }
  DOUBLES_EQUAL(7000.0, value(g::segment_end(pieces[3]).north_m), 0.0);
  DOUBLES_EQUAL(2300.0, value(g::segment_end(pieces[5]).east_m), 1e-2);
  DOUBLES_EQUAL(1000.0 * kPi / 2.0, value(g::segment_length_m(pieces[4])), 1e-2);
}

TEST(MissionWindow, AWindowedMissionFliesAsTheWholeMissionDoes) {
  // A lawnmower with rounded corners, 3 km across: whole, it fits one core path.
  std::vector<WireSegment> mission;
  for (int leg = 0; leg < 6; ++leg) {
    const double east = leg * 60.0;
    const bool north = leg % 2 == 0;
    mission.push_back(line(north ? 0 : 3000, east, north ? 3000 : 0, east));
    mission.push_back(line(north ? 3000 : 0, east, north ? 3000 : 0, east + 60.0));
  }
  mission.pop_back();
  g::Path<g::kMaxPathSegments> whole_path;
  for (const WireSegment& s : mission) {
    g::PathSegment p;
    CHECK(to_segment(s, p) == MissionResult::kOk);
    CHECK(whole_path.add(p) == g::PathError::kOk);
  }
  g::Guidance whole;
  CHECK(whole.configure(config()) == g::GuidanceError::kOk);
  CHECK(whole.set_path(whole_path) == g::GuidanceError::kOk);
  WindowedFlight windowed;
  windowed.start(mission);

  PointVehicle vehicle;
  double worst_cross_m = 0.0;
  double worst_progress_m = 0.0;
  int k = 0;
  for (; k < 200000; ++k) {
    const g::GuidanceOutput a = whole.update(vehicle.inputs(GridOrigin{}), real(kDt));
    const g::GuidanceOutput b = windowed.step(vehicle);
    worst_cross_m =
        std::fmax(worst_cross_m, std::fabs(value(a.cross_track_m) - value(b.cross_track_m)));
    worst_progress_m =
        std::fmax(worst_progress_m, std::fabs(value(a.progress_m) - windowed.progress_m));
    CHECK_EQUAL(a.complete, windowed.complete);
    if (a.complete) {
      break;
    }
    vehicle.move(a);
  }
  CHECK_TRUE(k < 200000);
  CHECK_TRUE(windowed.moves >= 10);        // a cut in every leg
  CHECK_TRUE(windowed.origin_moves >= 2);  // out to 3 km and back
  // Float rounding of the pieces' points and of the position filter, nothing more.
  CHECK_TRUE(worst_cross_m < 0.02);
  CHECK_TRUE(worst_progress_m < 0.05);
}

TEST(MissionWindow, ASurveyOf150KmReaches100KmWithEveryCoordinateInReach) {
  // 23.4 h at 1.8 m/s: 105 km north, a half circle, 45 km back.
  const std::array<WireSegment, 3> mission{line(0, 0, 105000, 0),
                                           half_circle(105000, 500, 500, 270, 5),
                                           line(105000, 1000, 60000, 1000)};
  WindowedFlight flight;
  flight.start(mission);
  PointVehicle vehicle;
  vehicle.speed_mps = 1.8;
  double farthest_m = 0.0;
  double worst_cross_m = 0.0;
  double last_progress_m = 0.0;
  double worst_progress_drop_m = 0.0;
  bool complete = false;
  int k = 0;
  for (; k < 24 * 36000; ++k) {
    const g::GuidanceOutput out = flight.step(vehicle);
    const double progress_m = flight.progress_m;
    if (k > 0) {
      worst_progress_drop_m = std::fmax(worst_progress_drop_m, last_progress_m - progress_m);
    }
    last_progress_m = progress_m;
    if (k > 12000) {  // past ILOS's approach from 6 m off (the first 2 km)
      worst_cross_m = std::fmax(worst_cross_m, std::fabs(value(out.cross_track_m)));
    }
    farthest_m = std::fmax(farthest_m, std::hypot(vehicle.north_m, vehicle.east_m));
    if (flight.complete) {
      complete = true;
      break;
    }
    vehicle.move(out);
  }
  const double length_m = 105000.0 + 500.0 * kPi + 45000.0;
  CHECK_TRUE(complete);
  DOUBLES_EQUAL(length_m, last_progress_m, 1.0);
  DOUBLES_EQUAL(60000.0, vehicle.north_m, 5.0);
  CHECK_TRUE(farthest_m > 105000.0);
  CHECK_TRUE(flight.widest_coordinate_m <= value(MissionWindow::kReachM));
  CHECK_TRUE(worst_progress_drop_m < 0.01);  // progress never steps back at a move
  CHECK_TRUE(worst_cross_m < 0.05);          // measured 0.020 m, on the half circle
  CHECK_TRUE(flight.moves > 70);
}

TEST(MissionWindow, ACornersArcBelongsToTheSegmentAfterIt) {
  // Two legs and a rounded corner: pieces a0 a1 | arc | b0 b1, the core's 0 1 2 3 4.
  const std::array<WireSegment, 2> mission{line(0, 0, 300, 0), line(300, 0, 300, 300)};
  MissionWindow window;
  CHECK(window.start(mission, kCornerRadiusM, GridOrigin{}) == WindowResult::kOk);
  LONGS_EQUAL(4, window.pieces().size());
  const std::uint8_t expected[] = {0, 0, 1, 1, 1};
  for (std::size_t core = 0; core < 5; ++core) {
    LONGS_EQUAL(expected[core], window.mission_segment(core));
  }
}

TEST(MissionWindow, ARunOfLegsWithoutAStraightPartIsFlownThrough) {
  // 5 km north, a staircase of 12 legs of 30.5 m whose 15 m corners leave 0.5 m of straight
  // each (not split: no window starts inside them), 5 km north again. The mission check
  // refuses a longer run (test_mission_check.cpp); this one the window moves through.
  std::vector<WireSegment> mission{line(0, 0, 5000, 0)};
  double n = 5000.0, e = 0.0;
  for (int i = 0; i < 12; ++i) {
    const double n1 = i % 2 == 0 ? n : n + 30.5, e1 = i % 2 == 0 ? e + 30.5 : e;
    mission.push_back(line(n, e, n1, e1));
    n = n1, e = e1;
  }
  mission.push_back(line(n, e, n + 5000.0, e));
  WindowedFlight flight;
  flight.start(mission);
  PointVehicle vehicle;
  int k = 0;
  for (; k < 200000 && !flight.complete; ++k) {
    const g::GuidanceOutput out = flight.step(vehicle);
    vehicle.move(out);
  }
  CHECK_TRUE(flight.complete);
  DOUBLES_EQUAL(n + 5000.0, vehicle.north_m, 5.0);
  CHECK_TRUE(flight.moves >= 6);
}
