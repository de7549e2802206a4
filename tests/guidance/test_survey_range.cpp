// The guidance's part of the survey range (docs/protocol.md "Survey range"): the origin of
// the navigation moved in flight (shift_origin), a window of a longer mission moved on
// (continue_path), and pieces of one split segment flown as one (continues).
#include <CppUTest/TestHarness.h>

#include <array>
#include <cmath>
#include <span>

#include "firmware/core/guidance/guidance.hpp"

using auv::core::R;
using auv::core::Real;
using namespace auv::core::guidance;

namespace {

constexpr double kDt = 0.1;
constexpr double kSpeed = 1.5;
constexpr double kCurrentEast = 0.25;

NedPoint ned(double n, double e, double d = 0.0) {
  return NedPoint{R(n), R(e), R(d)};
}

PathSegment line(double n0, double e0, double n1, double e1, double d0 = 5, double d1 = 5) {
  const SegmentResult made = make_line(ned(n0, e0, d0), ned(n1, e1, d1));
  CHECK(made.error == PathError::kOk);
  return made.segment;
}

PathSegment arc(double start_bearing_rad, double sweep_rad) {
  ArcSpec spec;
  spec.centre_north_m = R(100);
  spec.centre_east_m = R(-50);
  spec.radius_m = R(30);
  spec.start_bearing_rad = static_cast<Real>(start_bearing_rad);
  spec.sweep_rad = static_cast<Real>(sweep_rad);
  spec.depth_m = R(5);
  const SegmentResult made = make_arc(spec);
  CHECK(made.error == PathError::kOk);
  return made.segment;
}

/// ILOS, the position filter and rounded corners: every state the origin or a window touches.
GuidanceConfig survey_config() {
  GuidanceConfig config;
  use_law(config, GuidanceLaw::kIlos);
  config.position_filter_rps = R(0.2);
  config.corner_radius_m = R(15);
  config.position_filter_reset_m = R(10000);  // a filter not moved must not restart unseen
  return config;
}

/// A point vehicle at kSpeed along the heading it is given, in a current to the east.
struct PointVehicle {
  double north_m = -20.0;
  double east_m = 8.0;
  double heading_rad = 0.3;

  [[nodiscard]] GuidanceInputs inputs(double origin_north_m, double origin_east_m) const {
    GuidanceInputs in;
    in.position = ned(north_m - origin_north_m, east_m - origin_east_m, 5.0);
    in.heading_rad = static_cast<Real>(heading_rad);
    in.ground_north_mps = static_cast<Real>(kSpeed * std::cos(heading_rad));
    in.ground_east_mps = static_cast<Real>(kSpeed * std::sin(heading_rad) + kCurrentEast);
    in.surge_mps = static_cast<Real>(kSpeed);
    return in;
  }
  void move(const GuidanceOutput& out) {
    heading_rad = static_cast<double>(out.heading_ref_rad);
    north_m += kDt * kSpeed * std::cos(heading_rad);
    east_m += kDt * (kSpeed * std::sin(heading_rad) + kCurrentEast);
  }
};

Guidance configured(std::span<const PathSegment> path) {
  Guidance guidance;
  CHECK(guidance.configure(survey_config()) == GuidanceError::kOk);
  CHECK(guidance.set_path(path) == GuidanceError::kOk);
  return guidance;
}

}  // namespace

TEST_GROUP(SurveyRange){};

TEST(SurveyRange, PiecesOfOneLineOrCircleContinueAndNothingElseDoes) {
  CHECK_TRUE(continues(line(0, 0, 200, 100), line(200, 100, 400, 200)));
  CHECK_TRUE(continues(line(0, 0, 200, 0, 5, 7), line(200, 0, 300, 0, 7, 8)));   // same slope
  CHECK_FALSE(continues(line(0, 0, 200, 0), line(200, 0, 400, 1)));              // 0.14 deg kink
  CHECK_FALSE(continues(line(0, 0, 200, 0), line(200.02, 0, 400, 0)));           // 2 cm gap
  CHECK_FALSE(continues(line(0, 0, 200, 0, 5, 7), line(200, 0, 300, 0, 7, 7)));  // slope
  CHECK_FALSE(continues(line(0, 0, 200, 0), line(200, 0, 0, 0)));  // back the other way
  CHECK_TRUE(continues(arc(0.0, 1.0), arc(1.0, 2.5)));
  CHECK_FALSE(continues(arc(0.0, 1.0), arc(1.1, 2.5)));
  CHECK_FALSE(continues(arc(0.0, 1.0), line(0, 0, 10, 0)));
}

TEST(SurveyRange, AMovedOriginChangesNothingTheGuidanceAnswers) {
  const std::array<PathSegment, 2> path{line(0, 0, 400, 0), line(400, 0, 400, 300)};
  const std::array<PathSegment, 2> moved_path{line(0, 0, 400, 0), line(400, 0, 400, 300)};
  Guidance reference = configured(path);
  Guidance moved = configured(moved_path);
  PointVehicle vehicle;
  double origin_north_m = 0.0;
  double origin_east_m = 0.0;
  double worst_cross_m = 0.0;
  double worst_heading_rad = 0.0;
  double worst_progress_m = 0.0;
  double worst_closest_m = 0.0;
  for (int k = 0; k < 5000; ++k) {
    if (k == 1200 || k == 2500) {  // before and after the corner, the filter running
      moved.shift_origin(3000, -2000);
      origin_north_m += 3000.0;
      origin_east_m -= 2000.0;
    }
    const GuidanceOutput a = reference.update(vehicle.inputs(0.0, 0.0), R(kDt));
    const GuidanceOutput b = moved.update(vehicle.inputs(origin_north_m, origin_east_m), R(kDt));
    CHECK(a.status == GuidanceStatus::kOk);
    CHECK(b.status == GuidanceStatus::kOk);
    LONGS_EQUAL(a.segment_index, b.segment_index);
    worst_cross_m = std::fmax(worst_cross_m, std::fabs(a.cross_track_m - b.cross_track_m));
    worst_heading_rad =
        std::fmax(worst_heading_rad, std::fabs(a.heading_ref_rad - b.heading_ref_rad));
    worst_progress_m = std::fmax(worst_progress_m, std::fabs(a.progress_m - b.progress_m));
    worst_closest_m = std::fmax(
        worst_closest_m, std::fabs(a.closest.north_m - (b.closest.north_m + origin_north_m)));
    vehicle.move(a);
  }
  CHECK_TRUE(reference.last_output().complete);
  // Float rounding, nothing more: near 3.4 km a float's step is 0.24 mm, and the position
  // filter's correction (k dt = 0.02 per tick) lets a rounding of its state stand for
  // ~1 / (k dt) ticks, 1.2 cm (measured 1.25 cm). Not moved, the error would be kilometres.
  CHECK_TRUE(worst_cross_m < 0.02);
  CHECK_TRUE(worst_heading_rad < 0.005);
  CHECK_TRUE(worst_progress_m < 0.02);
  CHECK_TRUE(worst_closest_m < 0.02);
}

TEST(SurveyRange, AWindowThatMovesOnFliesAsTheWholePathDoes) {
  // One long leg split in two collinear pieces, a rounded corner, a last leg.
  const std::array<PathSegment, 3> whole{line(0, 0, 200, 0), line(200, 0, 400, 0),
                                         line(400, 0, 400, 300)};
  Guidance reference = configured(whole);
  Guidance windowed = configured(whole);
  PointVehicle vehicle;
  double offset_m = 0.0;
  bool moved_on = false;
  bool integral_kept = false;
  for (int k = 0; k < 5000; ++k) {
    const GuidanceInputs in = vehicle.inputs(0.0, 0.0);
    const GuidanceOutput a = reference.update(in, R(kDt));
    const GuidanceOutput b = windowed.update(in, R(kDt));
    if (a.segment_switched && a.segment_index == 1) {
      // Onto the second piece of the same line: ILOS goes on.
      integral_kept = std::fabs(a.ilos_integral_m) > 1e-3;
    }
    DOUBLES_EQUAL(a.cross_track_m, b.cross_track_m, 0.0);
    DOUBLES_EQUAL(a.heading_ref_rad, b.heading_ref_rad, 0.0);
    DOUBLES_EQUAL(a.ilos_integral_m, b.ilos_integral_m, 0.0);
    DOUBLES_EQUAL(a.progress_m, b.progress_m + offset_m, 1e-3);
    if (!moved_on && b.segment_index == 1) {
      Real dropped = R(0);
      CHECK(windowed.continue_path(std::span<const PathSegment>(whole).subspan(1), dropped) ==
            GuidanceError::kOk);
      DOUBLES_EQUAL(200.0, dropped, 1e-4);
      offset_m = dropped;
      moved_on = true;
    }
    vehicle.move(a);
  }
  CHECK_TRUE(moved_on);
  CHECK_TRUE(integral_kept);
  CHECK_TRUE(windowed.last_output().complete);
  LONGS_EQUAL(3, windowed.path().size());  // the second piece, the corner's arc, the last leg
}

TEST(SurveyRange, AWindowWhoseFirstSegmentIsNotTheOneFlownIsRefused) {
  const std::array<PathSegment, 3> whole{line(0, 0, 200, 0), line(200, 0, 400, 0),
                                         line(400, 0, 400, 300)};
  Guidance guidance = configured(whole);
  PointVehicle vehicle;
  const GuidanceOutput first = guidance.update(vehicle.inputs(0.0, 0.0), R(kDt));
  LONGS_EQUAL(0, first.segment_index);
  Real dropped = R(-1);
  CHECK(guidance.continue_path(std::span<const PathSegment>(whole).subspan(1), dropped) ==
        GuidanceError::kNotAContinuation);
  DOUBLES_EQUAL(-1.0, dropped, 0.0);
  LONGS_EQUAL(4, guidance.path().size());  // two pieces, the corner's arc, the last leg
  Guidance empty;
  CHECK(empty.configure(survey_config()) == GuidanceError::kOk);
  CHECK(empty.continue_path(whole, dropped) == GuidanceError::kNotAContinuation);
}
