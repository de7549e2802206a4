// Corners flown, not overshot (issue 11, part 3): the waypoints-3d scenario (seven
// waypoints, turns of 5-35 deg with slope changes up to 15 deg, a 0.3 m/s cross current)
// through the node, both autopilots, measured as the horizontal distance of the truth from
// the waypoint polyline itself. With the corners rounded (20 m), the turn-rate preview
// (2.75 s, eased with 0.8 of it) and, for the ANN, the heading lead on hard corners (2 s)
// every corner is within its bound 1.2 R (1 - cos(theta/2)) + 0.1 m (R = 16.2 m at full
// rudder) and the run's RMS within the 0.3 m; the paper's guidance (the leg switched
// at the waypoint) overshoots them by metres. docs/autopilot.md "Corners" has the numbers.
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "host_sim/mission/mission_runner.hpp"
#include "host_sim/mission/scenario.hpp"

// CppUTest last: its leak-detection macros redefine new.
#include <CppUTest/TestHarness.h>

using namespace auv::sim;
using auv::core::ControllerKind;

namespace {

constexpr double kTurningRadiusM = 16.2;  // 20 deg of rudder at 1.8 m/s (docs/vehicle-model.md)

struct Waypoint {
  double north, east;
};

struct Corners {
  MissionResult result;
  double rms_m = 0.0;
  std::vector<double> peak_m;   ///< per corner: largest distance within 40 m of it
  std::vector<double> bound_m;  ///< per corner: 1.2 R (1 - cos(theta/2)) + 0.1
};

double from_leg(double n, double e, const Waypoint& a, const Waypoint& b) {
  const double dn = b.north - a.north, de = b.east - a.east;
  const double t = std::fmin(
      1.0, std::fmax(0.0, ((n - a.north) * dn + (e - a.east) * de) / (dn * dn + de * de)));
  return std::hypot(n - (a.north + t * dn), e - (a.east + t * de));
}

Corners fly(ControllerKind controller, bool rounded) {
  ScenarioResult loaded = load_scenario("waypoints-3d", AUV_SCENARIO_DIR);
  CHECK_TRUE_TEXT(loaded.ok, loaded.error.c_str());
  Scenario& s = loaded.scenario;
  CHECK_EQUAL(20.0, s.corner_radius_m);
  if (!rounded) {
    s.corner_radius_m = 0.0;
    s.turn_preview_s = 0.0;
  }
  std::vector<Waypoint> w{
      {double(s.path.front().line.start.north_m), double(s.path.front().line.start.east_m)}};
  for (const auto& leg : s.path) {
    w.push_back({double(leg.line.end.north_m), double(leg.line.end.east_m)});
  }
  Corners c;
  c.peak_m.assign(w.size() - 2, 0.0);
  double sum2 = 0.0;
  int n = 0;
  MissionOptions o;
  o.controller = controller;
  c.result = run_mission(s, o, [&](const MissionTick& t) {
    if (t.autopilot.telemetry.complete) {
      return;  // past the end: no track to be across
    }
    const double north = t.truth.eta(0), east = t.truth.eta(1);
    double d = 1e9;
    for (std::size_t i = 0; i + 1 < w.size(); ++i) {
      d = std::fmin(d, from_leg(north, east, w[i], w[i + 1]));
    }
    sum2 += d * d;
    ++n;
    for (std::size_t k = 1; k + 1 < w.size(); ++k) {
      if (std::hypot(north - w[k].north, east - w[k].east) < 40.0) {
        c.peak_m[k - 1] = std::fmax(c.peak_m[k - 1], d);
      }
    }
  });
  c.rms_m = std::sqrt(sum2 / n);
  for (std::size_t k = 1; k + 1 < w.size(); ++k) {
    const double a = std::atan2(w[k].east - w[k - 1].east, w[k].north - w[k - 1].north);
    const double b = std::atan2(w[k + 1].east - w[k].east, w[k + 1].north - w[k].north);
    const double turn = std::fabs(std::remainder(b - a, 2.0 * std::numbers::pi));
    c.bound_m.push_back(1.2 * kTurningRadiusM * (1.0 - std::cos(turn / 2.0)) + 0.1);
  }
  std::printf("\n  %s, %s: RMS %.3f m; corner peaks (bound)",
              controller == ControllerKind::kAdaptive ? "ann" : "pid",
              rounded ? "corners rounded 20 m, preview 2.75 s" : "the paper's guidance", c.rms_m);
  for (std::size_t k = 0; k < c.peak_m.size(); ++k) {
    std::printf(" %.2f (%.2f)", c.peak_m[k], c.bound_m[k]);
  }
  return c;
}

void check_rounded(const Corners& c) {
  CHECK_TRUE(c.result.completed);
  CHECK(c.rms_m <= 0.3);  // the bound for the whole run
  for (std::size_t k = 0; k < c.peak_m.size(); ++k) {
    CHECK(c.peak_m[k] <= c.bound_m[k]);  // the bound at each corner
  }
}

}  // namespace

TEST_GROUP(Corners){};

TEST(Corners, AdaptiveFliesEveryCornerWithinItsBound) {
  check_rounded(fly(ControllerKind::kAdaptive, true));
}

TEST(Corners, BaselineFliesEveryCornerWithinItsBound) {
  check_rounded(fly(ControllerKind::kBaseline, true));
}

TEST(Corners, ThePapersGuidanceOvershootsTheSameCornersByMetres) {
  const Corners c = fly(ControllerKind::kAdaptive, false);
  CHECK_TRUE(c.result.completed);
  CHECK(c.peak_m[2] > 4.0);  // measured 6.7 m
  CHECK(c.rms_m > 0.8);      // measured 1.16 m
}
