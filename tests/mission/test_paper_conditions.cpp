// The paper's own conditions (`--paper-conditions`, docs/autopilot.md): the float core alone,
// no node, no bus, at 0.01 s, with ideal actuators. On the paper spiral with the 0.25 m/s
// current the adaptive autopilot (tuned gains) converges, ideal servos on +-20 deg fins from
// rest and without any actuator limit from cruise speed, to steady errors that a regression
// breaks; the runs are deterministic; nothing saturates and the actuators are their command;
// what the conditions exclude is refused.
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <sstream>
#include <string>

#include "host_sim/mission/metrics.hpp"
#include "host_sim/mission/mission_output.hpp"
#include "host_sim/mission/mission_runner.hpp"
#include "host_sim/mission/paper_conditions.hpp"
#include "host_sim/mission/scenario.hpp"

// CppUTest last: its leak-detection macros redefine new.
#include <CppUTest/TestHarness.h>

using namespace auv::sim;
using auv::core::ControllerKind;
using auv::core::GainPreset;

namespace {

constexpr double kInfinite = std::numeric_limits<double>::infinity();

struct Flown {
  MissionResult result;
  ErrorMetrics steady;
  ConvergenceTimes convergence;
  std::string log;
  double max_rudder_cmd_rad = 0.0;
  double max_command_gap = 0.0;  ///< |actuator - command of the tick before| (ideal: 0)
  /// Steady ticks with a fin at its limit, but for the last: the tick that finds the path
  /// complete is flown no more, and the end of the depth ramp kicks its stern command.
  int steady_saturated_ticks = 0;
};

Scenario spiral(double current_mps, double start_surge_mps) {
  ScenarioResult loaded = load_scenario("paper-spiral", AUV_SCENARIO_DIR);
  CHECK_TRUE(loaded.ok);
  Scenario s = loaded.scenario;
  s.current.speed_mps = current_mps;
  s.current.direction_rad = std::numbers::pi / 2.0;
  s.start_surge_mps = start_surge_mps;
  return s;
}

MissionOptions paper_conditions(ControllerKind controller, double fin_limit_rad) {
  MissionOptions o;
  o.controller = controller;
  o.gains = GainPreset::kTuned;
  o.paper_conditions = true;
  o.paper_fin_limit_rad = fin_limit_rad;
  return o;
}

Flown fly(const Scenario& s, const MissionOptions& o) {
  Flown f;
  MetricsAccumulator steady(s.steady_from_s);
  ConvergenceTracker convergence;
  std::ostringstream log;
  auv::core::ActuatorCommand previous{};
  bool first = true;
  f.result = run_mission(s, o, [&](const MissionTick& t) {
    steady.add(t);
    convergence.add(t);
    write_log_row(log, t, 2);
    const auto& c = t.autopilot.command;
    f.max_rudder_cmd_rad = std::max(f.max_rudder_cmd_rad, std::fabs(double(c.rudder_rad)));
    if (!first) {  // the plant's actuators at this tick against the command of the last one
      const auto& a = t.truth.act;
      f.max_command_gap = std::max(
          {f.max_command_gap, std::fabs(a.rudder_rad - previous.rudder_rad),
           std::fabs(a.stern_rad - previous.stern_rad), std::fabs(a.rpm_port - previous.rpm_port)});
    }
    previous = c;
    first = false;
    const auto& tl = t.autopilot.telemetry;
    if (t.time_s >= s.steady_from_s && !tl.complete &&
        (tl.rudder_saturated || tl.stern_saturated)) {
      ++f.steady_saturated_ticks;
    }
  });
  f.steady = steady.result();
  f.convergence = convergence.result();
  f.log = log.str();
  return f;
}

void print(const char* name, const Flown& f) {
  std::printf(
      "\n  %s: %s at %.2f s, steady cross-track %.4f / %.4f m, depth %.4f / %.4f m, speed %.4f / "
      "%.4f m/s (RMS / max), converged y %.2f z %.2f u %.2f s, largest rudder command %.1f deg",
      name, f.result.completed ? "completed" : "NOT completed", f.result.end_time_s,
      f.steady.cross_track_rms_m, f.steady.cross_track_max_m, f.steady.depth_rms_m,
      f.steady.depth_max_m, f.steady.speed_rms_mps, f.steady.speed_max_mps,
      f.convergence.cross_track_s, f.convergence.depth_s, f.convergence.speed_s,
      f.max_rudder_cmd_rad * 180.0 / std::numbers::pi);
}

/// Completed, at 100 Hz, nothing saturated, the actuators at their command.
void check_ideal_run(const Flown& f) {
  CHECK_TRUE(f.result.completed);
  CHECK(f.result.error.empty());
  CHECK_FALSE(f.result.surfaced);
  // Ticks of 0.01 s: every row of the log is one.
  DOUBLES_EQUAL(f.result.end_time_s, 0.01 * (f.result.ticks - 1), 1e-6);
  CHECK(f.steady.samples > 20000);
  LONGS_EQUAL(0, f.steady_saturated_ticks);
  DOUBLES_EQUAL(0.0, f.max_command_gap, 1e-3);
}

}  // namespace

TEST_GROUP(PaperConditions){};

// Measured: 0.056 / 0.092 m, 3.5 / 5.6 mm, 2.0 / 3.5 mm/s, cross-track converged at 71.0 s.
// The bound was 65 s until the tuned steering law observed the yaw rate and adapted on the
// observer's error (session 9): the approach now overshoots to 0.567 m at 68 s, 6.7 cm
// outside the 0.5 m band (0.48 m without the composite term, in the band for good at
// 60.1 s; steady 0.054 / 0.098 m), so the band is entered for good 11 s later. 72 s as for
// the approach from cruise speed below, which overshoots the same band the same way; the
// trade (the +-30 % campaigns' cross-track ratio 0.89 -> 0.79) is in docs/robustness.md.
TEST(PaperConditions, AnnTunedWithIdealServosOnRealFinsConvergesFromRestInTheCurrent) {
  const Flown f = fly(spiral(0.25, 0.0),
                      paper_conditions(ControllerKind::kAdaptive, 20.0 * std::numbers::pi / 180.0));
  print("ann tuned, 0.01 s, ideal servos on +-20 deg fins, from rest, 0.25 m/s", f);
  check_ideal_run(f);
  CHECK(f.steady.cross_track_rms_m <= 0.075);
  CHECK(f.steady.cross_track_max_m <= 0.14);
  CHECK(f.steady.depth_rms_m <= 0.005);
  CHECK(f.steady.depth_max_m <= 0.007);
  CHECK(f.steady.speed_rms_mps <= 0.004);
  CHECK(f.convergence.cross_track_s > 0.0 && f.convergence.cross_track_s <= 72.0);
  CHECK(f.convergence.depth_s >= 0.0 && f.convergence.speed_s >= 0.0);
}

// Measured: 0.054 / 0.103 m, 3.5 / 5.5 mm, 2.0 / 3.4 mm/s, converged at 69.2 s; the rudder is
// commanded to 310 deg in the first seconds (no limit is what the paper assumes). Converged at
// 58.1 s with the sideslip and the current's crab filtered together (1 s): the approach now
// overshoots to +0.547 m at 66.5 s, 5 cm outside the 0.5 m band, and the band is entered for
// good at 69.3 s (issue 10, part 1; the bound was 65 s).
TEST(PaperConditions, AnnTunedWithoutAnyActuatorLimitConvergesFromCruiseSpeedInTheCurrent) {
  const Flown f = fly(spiral(0.25, 1.8), paper_conditions(ControllerKind::kAdaptive, kInfinite));
  print("ann tuned, 0.01 s, ideal actuators without limits, from 1.8 m/s, 0.25 m/s", f);
  check_ideal_run(f);
  CHECK(f.max_rudder_cmd_rad > 0.5);  // beyond any real fin: the limits are open
  CHECK(f.steady.cross_track_rms_m <= 0.08);
  CHECK(f.steady.cross_track_max_m <= 0.15);
  CHECK(f.steady.depth_rms_m <= 0.005);
  CHECK(f.steady.depth_max_m <= 0.007);
  CHECK(f.steady.speed_rms_mps <= 0.004);
  CHECK(f.convergence.cross_track_s > 0.0 && f.convergence.cross_track_s <= 72.0);
}

// Measured: 0.073 / 0.132 m, 16 / 27 mm, converged at 57.7 s, rudder commanded to 90 deg.
TEST(PaperConditions, BaselineWithoutAnyActuatorLimitConvergesFromRestInTheCurrent) {
  const Flown f = fly(spiral(0.25, 0.0), paper_conditions(ControllerKind::kBaseline, kInfinite));
  print("pid, 0.01 s, ideal actuators without limits, from rest, 0.25 m/s", f);
  check_ideal_run(f);
  CHECK(f.max_rudder_cmd_rad > 0.5);
  CHECK(f.steady.cross_track_rms_m <= 0.11);
  CHECK(f.steady.depth_rms_m <= 0.018);
  CHECK(f.steady.speed_rms_mps <= 0.004);
}

TEST(PaperConditions, ARunIsBitReproducible) {
  const Scenario s = spiral(0.25, 0.0);
  const MissionOptions o = paper_conditions(ControllerKind::kAdaptive, 0.349);
  const Flown a = fly(s, o);
  const Flown b = fly(s, o);
  CHECK(a.log.size() > 1000000);
  CHECK(a.log == b.log);
}

TEST(PaperConditions, TheConfigurationOpensEveryActuatorLimitAndStepsAtTheRunsPeriod) {
  const Scenario s = spiral(0.0, 0.0);
  MissionOptions o = paper_conditions(ControllerKind::kAdaptive, kInfinite);
  const auv::core::AutopilotConfig c = paper_conditions_config(s, o);
  DOUBLES_EQUAL(0.01, c.period_s, 1e-9);
  DOUBLES_EQUAL(0.02, c.diving.filter_time_constant_s, 1e-9);
  CHECK(c.limits.fin_limit_rad >= kOpenLimit && c.limits.fin_rate_limit_rps >= kOpenLimit);
  CHECK(c.limits.rpm_limit >= kOpenLimit && c.limits.rpm_rate_limit_per_s >= kOpenLimit);
  CHECK(c.diving.stern_limit_rad >= kOpenLimit && c.steering.rudder_limit_rad >= kOpenLimit);
  CHECK(c.speed.thrust_max_n > 1e6 && c.baseline_speed.pid.output_max > 1e6);
  CHECK(c.baseline_heading.pid.output_max >= kOpenLimit);
  CHECK(c.baseline_depth.pitch_pid.output_max >= kOpenLimit);
  o.paper_fin_limit_rad = 0.3;
  o.paper_period_s = 0.05;
  const auv::core::AutopilotConfig d = paper_conditions_config(s, o);
  DOUBLES_EQUAL(0.05, d.period_s, 1e-9);
  DOUBLES_EQUAL(0.3, d.limits.fin_limit_rad, 1e-7);
  DOUBLES_EQUAL(0.3, d.steering.rudder_limit_rad, 1e-7);
  DOUBLES_EQUAL(0.3, d.diving.stern_limit_rad, 1e-7);
}

TEST(PaperConditions, WhatTheConditionsExcludeIsRefused) {
  const auto refused = [](const Scenario& s, const MissionOptions& o, const char* says) {
    const MissionResult r = run_mission(s, o, [](const MissionTick&) {});
    CHECK_FALSE(r.configured);
    if (r.error.find(says) == std::string::npos) {
      FAIL(("expected '" + std::string(says) + "' in: " + r.error).c_str());
    }
  };
  const Scenario s = spiral(0.0, 0.0);
  MissionOptions o = paper_conditions(ControllerKind::kAdaptive, kInfinite);
  o.core = CoreKind::kFixed;
  refused(s, o, "float core");
  o = paper_conditions(ControllerKind::kAdaptive, kInfinite);
  o.bus = "vcan0";
  refused(s, o, "no --bus");
  o = paper_conditions(ControllerKind::kAdaptive, kInfinite);
  o.paper_period_s = 0.015;
  refused(s, o, "whole number");
  o = paper_conditions(ControllerKind::kAdaptive, kInfinite);
  Scenario noisy = s;
  noisy.navigation.white.position_m = 0.1;
  refused(noisy, o, "exact navigation");
  Scenario faulty = s;
  faulty.actuators.rudder_offset_rad = 0.01;
  refused(faulty, o, "ideal actuators");
}
