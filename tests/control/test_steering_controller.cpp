// SteeringController (paper Sec. 3.3.2) flown at 0.1 s against the Nomoto-like model
// dr/dt = -a r + b delta_r + d with the true damping a = 0.558 1/s (unknown to the law,
// which starts from f_hat = 0), a rudder 10 % weaker than nominal (b = 0.9 b_nom) and a
// constant yaw disturbance d = 0.005 rad/s^2 (about 3 deg of rudder); fin lag 0.1 s.
#include <CppUTest/TestHarness.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>

#include "firmware/core/control/steering_controller.hpp"
#include "reduced_models.hpp"

using auv::core::R;
using auv::core::Real;
using namespace auv::core::control;
using namespace control_test;

namespace {

constexpr double kU = 1.8;
constexpr double kTurnRate = 0.06;  // the paper spiral: 1.8 m/s on a 30 m radius

double nominal_b() {
  const Nominal n;
  return n.n_dr * kU * kU / n.iz;  // -0.154
}

YawPlant mismatched_plant(double disturbance = 0.005) {
  const Nominal n;
  return YawPlant{-n.n_ur * kU / n.iz, 0.9 * nominal_b(), disturbance};
}

struct Ref {
  double psi, rate, accel;
};

Real step(SteeringController& c, const YawPlant& p, const Ref& ref, double u = kU) {
  const auto out =
      c.update({static_cast<Real>(p.psi), static_cast<Real>(ref.psi), static_cast<Real>(ref.rate),
                static_cast<Real>(ref.accel), static_cast<Real>(p.r), static_cast<Real>(u), R(0)},
               R(0.1));
  CHECK(out.status == ControlStatus::kOk);
  return out.rudder_rad;
}

struct Flight {
  double overshoot_rad = 0.0;
  double max_abs_error_after_60s = 0.0;
  double final_error = 0.0;
};

Flight fly_step(SteeringController& c, YawPlant p, double target, int steps) {
  Flight f;
  for (int k = 0; k < steps; ++k) {
    const Real cmd = step(c, p, {target, 0.0, 0.0});
    CHECK(std::fabs(cmd) <= c.config().rudder_limit_rad);
    p.step(cmd);
    const double e = wrap_pi(p.psi - target);
    f.overshoot_rad = std::max(f.overshoot_rad, target > 0 ? e : -e);
    if (0.1 * k >= 60.0)
      f.max_abs_error_after_60s = std::max(f.max_abs_error_after_60s, std::fabs(e));
    f.final_error = e;
  }
  return f;
}

}  // namespace

TEST_GROUP(SteeringController) {
  SteeringController tuned{SteeringControllerConfig::tuned()};
  SteeringController paper{SteeringControllerConfig::paper()};
};

TEST(SteeringController, PaperPresetMapsThePaperGainsAndTheNegativeRudderEffectiveness) {
  const SteeringControllerConfig& p = paper.config();
  CHECK(paper.configured());
  DOUBLES_EQUAL(2.8, p.k_per_s, 1e-7);
  DOUBLES_EQUAL(0.1, p.lambda_psi_rps, 1e-7);
  DOUBLES_EQUAL(2.0, p.gamma1, 0.0);
  DOUBLES_EQUAL(1.5, p.gamma2, 0.0);
  DOUBLES_EQUAL(1.0, p.lyapunov_q / (2.0 * p.k_per_s), 1e-6);  // P = 1
  DOUBLES_EQUAL(-0.154, p.b_initial_rps2_per_rad, 5e-4);
  CHECK(p.b_max_rps2_per_rad < 0.0f);  // the interval keeps the sign
  CHECK(p.b_min_rps2_per_rad <= p.b_initial_rps2_per_rad);
  DOUBLES_EQUAL(0.0, paper.network().weight_norm(), 0.0);
}

TEST(SteeringController, OneStepImplementsEquations57And66) {
  // Tuned: K = 0.6, P = 1, kappa = 0.02, lambda = 0.1, W = 0, b_hat = -0.15396.
  // e = 0.1, de/dt = 0: s = 0.06, nu = -0.02 * 0.06 / 0.16 = -0.0075,
  // delta_r = (-K s + nu) / b_hat = (-0.036 - 0.0075) / -0.15396 = 0.28254 (unsaturated).
  const YawPlant p = mismatched_plant();
  const Real b0 = tuned.config().b_initial_rps2_per_rad;
  const auto out = tuned.update({R(0.1), R(0), R(0), R(0), R(0), R(1.8), R(0)}, R(0.1));
  CHECK_FALSE(out.saturated);
  DOUBLES_EQUAL(0.06, tuned.state().filtered_error_rps, 1e-6);
  DOUBLES_EQUAL(-0.0075, tuned.state().robust_term_rps2, 1e-6);
  DOUBLES_EQUAL((-0.036 - 0.0075) / b0, out.rudder_rad, 1e-5);
  // Eq. 59: b_hat += gamma2 rho delta_r P s dt with rho = 1 at 1.8 m/s.
  DOUBLES_EQUAL(b0 + 0.05 * out.rudder_rad * 0.06 * 0.1, tuned.state().b_hat_rps2_per_rad, 1e-7);
  (void)p;
}

TEST(SteeringController, HeadingTooFarToStarboardGivesPositiveRudder) {
  // b < 0: a positive rudder turns to port, reducing psi.
  const YawPlant p = mismatched_plant();
  CHECK(step(tuned, p, {-0.05, 0.0, 0.0}) > R(0));
  tuned.reset();
  CHECK(step(tuned, p, {0.05, 0.0, 0.0}) < R(0));
}

TEST(SteeringController, HeadingErrorTakesTheShortWayRoundAcrossPi) {
  YawPlant p = mismatched_plant();
  p.psi = deg(179);
  // psi_d = -179 deg is 2 deg to starboard of psi: e = -2 deg, turn to starboard.
  CHECK(step(tuned, p, {deg(-179), 0.0, 0.0}) < R(0));
  DOUBLES_EQUAL(deg(-2), tuned.state().heading_error_rad, 1e-5);
}

TEST(SteeringController, TunedTracksAHeadingStepDespiteUnknownDampingMismatchAndDisturbance) {
  const Flight f = fly_step(tuned, mismatched_plant(), deg(30), 3000);
  CHECK(f.overshoot_rad < deg(3));
  CHECK(f.max_abs_error_after_60s < deg(0.5));
  // No leakage in eq. 59: the only equilibrium has s = 0 and de/dt = 0, so e = 0.
  DOUBLES_EQUAL(0.0, f.final_error, 1e-3);
}

TEST(SteeringController, PaperPresetTracksAHeadingStepToo) {
  const Flight f = fly_step(paper, mismatched_plant(), deg(30), 3000);
  CHECK(f.overshoot_rad < deg(3));
  CHECK(f.max_abs_error_after_60s < deg(0.5));
  DOUBLES_EQUAL(0.0, f.final_error, 1e-3);
}

TEST(SteeringController, TracksTheSpiralTurnRateRamp) {
  // A steady turn at 0.06 rad/s needs 0.558 * 0.06 / 0.1386 = 0.24 rad of rudder plus 0.036
  // for d: 16 deg, inside the 20 deg limit; f_hat must learn the damping to remove the lag.
  for (SteeringController* c : {&tuned, &paper}) {
    YawPlant p = mismatched_plant();
    double e = 0.0;
    for (int k = 0; k < 3000; ++k) {
      const double t = 0.1 * k;
      const Ref ref{wrap_pi(kTurnRate * t), kTurnRate, 0.0};
      const Real cmd = step(*c, p, ref);
      p.step(cmd);
      e = wrap_pi(p.psi - wrap_pi(kTurnRate * (t + 0.1)));
      if (t >= 60.0)
        CHECK(std::fabs(e) < deg(1));
    }
    DOUBLES_EQUAL(0.0, e, 1e-3);
    CHECK(c->state().f_hat_rps2 < 0.0f);  // it learnt a damping-like term at r > 0
  }
}

TEST(SteeringController, ConvergesWithEitherSignOfTheRudderEffectiveness) {
  SteeringControllerConfig mirrored = SteeringControllerConfig::tuned();
  mirrored.b_initial_rps2_per_rad = -mirrored.b_initial_rps2_per_rad;
  const Real lo = mirrored.b_min_rps2_per_rad;
  mirrored.b_min_rps2_per_rad = -mirrored.b_max_rps2_per_rad;
  mirrored.b_max_rps2_per_rad = -lo;
  SteeringController c(mirrored);
  CHECK(c.configured());
  YawPlant p = mismatched_plant();
  p.b = -p.b;  // a positive rudder turns to starboard
  const Flight f = fly_step(c, p, deg(30), 3000);
  CHECK(f.max_abs_error_after_60s < deg(0.5));
  CHECK(c.state().b_hat_rps2_per_rad > 0.0f);
}

TEST(SteeringController, AdaptationIsFrozenWhileTheRudderSaturates) {
  const YawPlant p = mismatched_plant();
  const Real b0 = tuned.config().b_initial_rps2_per_rad;
  for (int k = 0; k < 20; ++k) {
    (void)step(tuned, p, {deg(60), 0.0, 0.0});
    CHECK(tuned.state().saturated);
  }
  DOUBLES_EQUAL(0.0, tuned.network().weight_norm(), 0.0);
  DOUBLES_EQUAL(b0, tuned.state().b_hat_rps2_per_rad, 0.0);
}

TEST(SteeringController, WeightsAndBHatStayInsideTheirBoundsUnderAPersistentDisturbance) {
  // The network is capped at 0.002 and cannot carry d = 0.02 rad/s^2, so s stays away from 0
  // and eq. 59 integrates b_hat one way. At an equilibrium with s = 0, b_hat delta_r =
  // -f_hat with delta_r = -d / b = 0.16 rad: b_hat ~ -0.002 / 0.16 = -0.013, outside
  // [b_min, b_max] = [-0.46, -0.051]: b_hat must run to b_max (the bound nearest 0) and stop.
  // Quasi-statically -(K + kappa/lambda) s = b_hat delta_r + f_hat, so db_hat/dt = gamma2
  // delta_r s pulls b_hat towards -0.013 with time constant (K + kappa/lambda) /
  // (gamma2 delta_r^2) = 0.8 / (gamma2 0.026): 77 s with gamma2 = 0.5, so 600 s is plenty.
  SteeringControllerConfig cfg = SteeringControllerConfig::tuned();
  cfg.network.weight_bound = R(0.002);
  cfg.gamma2 = R(0.5);
  SteeringController c(cfg);
  YawPlant p = mismatched_plant(0.02);
  Real b_seen_max = cfg.b_min_rps2_per_rad;
  for (int k = 0; k < 6000; ++k) {
    p.step(step(c, p, {0.0, 0.0, 0.0}));
    const Real b = c.state().b_hat_rps2_per_rad;
    CHECK(b >= cfg.b_min_rps2_per_rad && b <= cfg.b_max_rps2_per_rad);
    CHECK(c.network().weight_norm() <= 0.002f * 1.0001f);
    b_seen_max = std::max(b_seen_max, b);
  }
  DOUBLES_EQUAL(cfg.b_max_rps2_per_rad, b_seen_max, 1e-6);
  DOUBLES_EQUAL(0.002, c.network().weight_norm(), 1e-5);
  CHECK(std::fabs(p.psi) < deg(10));  // still holding the heading roughly
}

TEST(SteeringController, EffectivenessScalesWithSpeedSquared) {
  SteeringController half(SteeringControllerConfig::tuned());
  const Real at_design =
      tuned.update({R(0.02), R(0), R(0), R(0), R(0), R(1.8), R(0)}, R(0.1)).rudder_rad;
  const Real at_half =
      half.update({R(0.02), R(0), R(0), R(0), R(0), R(0.9), R(0)}, R(0.1)).rudder_rad;
  DOUBLES_EQUAL(4.0 * at_design, at_half, 1e-5);  // b_eff = b_hat (0.9 / 1.8)^2
  SteeringControllerConfig fixed = SteeringControllerConfig::tuned();
  fixed.scale_b_with_speed2 = false;
  SteeringController c(fixed);
  DOUBLES_EQUAL(at_design,
                c.update({R(0.02), R(0), R(0), R(0), R(0), R(0.9), R(0)}, R(0.1)).rudder_rad, 1e-6);
}

TEST(SteeringController, NoNanFromRestAndAdaptationFrozenBelowTheSpeedGuard) {
  // The paper mission starts at rest heading 90 deg.
  for (SteeringController* c : {&tuned, &paper}) {
    YawPlant p = mismatched_plant();
    p.psi = deg(90);
    for (int k = 0; k < 200; ++k) {
      const Real cmd = step(*c, p, {deg(-170), 0.01, 0.001}, 0.0);
      CHECK(std::isfinite(cmd));
      CHECK(std::fabs(cmd) <= c->config().rudder_limit_rad);
      CHECK(c->state().low_speed);
      p.step(0.0);  // at rest the rudder does nothing
    }
    DOUBLES_EQUAL(0.0, c->network().weight_norm(), 0.0);
    DOUBLES_EQUAL(c->config().b_initial_rps2_per_rad, c->state().b_hat_rps2_per_rad, 0.0);
  }
}

TEST(SteeringController, HugeFiniteInputsGiveFiniteBoundedOutput) {
  const Real big = R(3.0e38);
  const Real cases[][7] = {{big, -big, big, -big, big, big, -big},
                           {-big, big, -big, big, -big, -big, big},
                           {R(1e30), R(0), R(0), R(0), R(1e-30), R(1e-30), R(0)}};
  for (const auto& in : cases) {
    for (int k = 0; k < 10; ++k) {
      const auto out = tuned.update({in[0], in[1], in[2], in[3], in[4], in[5], in[6]}, R(0.1));
      CHECK(std::isfinite(out.rudder_rad));
      CHECK(std::isfinite(tuned.state().b_hat_rps2_per_rad));
      CHECK(std::isfinite(tuned.network().weight_norm()));
    }
  }
}

TEST(SteeringController, NonFiniteInputHoldsTheLastOutput) {
  const Real first =
      tuned.update({R(0.05), R(0), R(0), R(0), R(0), R(1.8), R(0)}, R(0.1)).rudder_rad;
  const auto out = tuned.update({R(0.05), R(0), R(0), R(0), std::nanf(""), R(1.8), R(0)}, R(0.1));
  CHECK(out.status == ControlStatus::kInvalidInput);
  DOUBLES_EQUAL(first, out.rudder_rad, 0.0);
  CHECK(tuned.update({R(0), R(0), R(0), R(0), R(0), R(1.8), R(0)}, std::nanf("")).status ==
        ControlStatus::kInvalidTimeStep);
}

TEST(SteeringController, ResetRestoresTheInitialState) {
  YawPlant p = mismatched_plant();
  for (int k = 0; k < 600; ++k)
    p.step(step(tuned, p, {deg(20), 0.0, 0.0}));
  CHECK(tuned.network().weight_norm() > 0.0f);
  tuned.reset();
  DOUBLES_EQUAL(0.0, tuned.network().weight_norm(), 0.0);
  DOUBLES_EQUAL(tuned.config().b_initial_rps2_per_rad, tuned.state().b_hat_rps2_per_rad, 0.0);
  SteeringController fresh(SteeringControllerConfig::tuned());
  YawPlant a = mismatched_plant();
  for (int k = 0; k < 5; ++k) {
    const Real x = step(fresh, a, {deg(5), 0.0, 0.0});
    DOUBLES_EQUAL(x, step(tuned, a, {deg(5), 0.0, 0.0}), 0.0);
    a.step(x);
  }
}

TEST(SteeringController, InvalidConfigurationIsRefused) {
  SteeringControllerConfig bad = SteeringControllerConfig::tuned();
  bad.b_max_rps2_per_rad = R(0.01);  // the interval would hold 0
  CHECK(tuned.configure(bad) == ConfigError::kBadPlantData);
  bad = SteeringControllerConfig::tuned();
  bad.b_initial_rps2_per_rad = R(-1);  // outside the interval
  CHECK(tuned.configure(bad) == ConfigError::kBadPlantData);
  bad = SteeringControllerConfig::tuned();
  bad.k_per_s = R(0);
  CHECK(tuned.configure(bad) == ConfigError::kBadGain);
  bad = SteeringControllerConfig::tuned();
  bad.accel_ff_time_constant_s = R(-0.1);
  CHECK(tuned.configure(bad) == ConfigError::kBadGain);
  bad = SteeringControllerConfig::tuned();
  bad.network.weight_bound = R(0);
  CHECK(tuned.configure(bad) == ConfigError::kBadNetwork);
  DOUBLES_EQUAL(0.6, tuned.config().k_per_s, 1e-7);
}

TEST(SteeringController, TunedLowPassesTheReferenceAccelerationThePaperLawDoesNot) {
  // At e = de/dt = 0 with W = 0 the rudder is (accel_ff + nu(0) = accel_ff) / b_hat.
  const Real b0 = tuned.config().b_initial_rps2_per_rad;
  DOUBLES_EQUAL(0.3, tuned.config().accel_ff_time_constant_s, 1e-6);
  DOUBLES_EQUAL(0.0, paper.config().accel_ff_time_constant_s, 0.0);
  // The first sample starts the filter; a one-tick spike of 0.02 rad/s^2 (omega^2 times
  // 0.08 rad of noise on psi_d) then moves the tuned law's feedforward by dt / tau of it.
  (void)tuned.update({R(0), R(0), R(0), R(0), R(0), R(1.8), R(0)}, R(0.1));
  const auto spiked = tuned.update({R(0), R(0), R(0), R(0.02), R(0), R(1.8), R(0)}, R(0.1));
  DOUBLES_EQUAL(0.02 / 3.0, tuned.state().accel_ff_rps2, 1e-5);
  DOUBLES_EQUAL(0.02 / 3.0 / b0, spiked.rudder_rad, 1e-4);
  // A held acceleration (entering a turn) is followed: within 1 % after 5 tau.
  for (int k = 0; k < 15; ++k) {
    (void)tuned.update({R(0), R(0), R(0), R(0.02), R(0), R(1.8), R(0)}, R(0.1));
  }
  DOUBLES_EQUAL(0.02, tuned.state().accel_ff_rps2, 0.0002);
  // The paper's law takes the spike whole (eq. 66).
  const Real bp = paper.config().b_initial_rps2_per_rad;
  (void)paper.update({R(0), R(0), R(0), R(0), R(0), R(1.8), R(0)}, R(0.1));
  const auto whole = paper.update({R(0), R(0), R(0), R(0.02), R(0), R(1.8), R(0)}, R(0.1));
  DOUBLES_EQUAL(0.02, paper.state().accel_ff_rps2, 1e-6);
  DOUBLES_EQUAL(0.02 / bp, whole.rudder_rad, 1e-4);
}

namespace {

struct ObservedTurn {
  double used_error_rms_rps = 0.0;      ///< r as the law used it against the true r
  double measured_error_rms_rps = 0.0;  ///< the noisy measurement against the true r
  double heading_error_rms_rad = 0.0;
};

/// The spiral's turn (0.06 rad/s) on the mismatched plant with white noise of sigma on the
/// measured yaw rate (MEMS grade: 0.3 deg/s), statistics over 100..300 s.
ObservedTurn fly_noisy_turn(SteeringController& c, double sigma_rps) {
  YawPlant p = mismatched_plant();
  std::uint32_t lcg = 12345u;
  const auto uniform = [&lcg] {
    lcg = lcg * 1664525u + 1013904223u;
    return (static_cast<double>(lcg >> 8) + 0.5) / 16777216.0;
  };
  ObservedTurn o;
  int n = 0;
  for (int k = 0; k < 3000; ++k) {
    const double t = 0.1 * k;
    // Sum of 12 uniforms: unit variance, close enough to normal for this.
    double z = -6.0;
    for (int i = 0; i < 12; ++i)
      z += uniform();
    const double r_measured = p.r + sigma_rps * z;
    const Ref ref{wrap_pi(kTurnRate * t), kTurnRate, 0.0};
    const auto out =
        c.update({static_cast<Real>(p.psi), static_cast<Real>(ref.psi), static_cast<Real>(ref.rate),
                  R(0), static_cast<Real>(r_measured), static_cast<Real>(kU), R(0)},
                 R(0.1));
    CHECK(out.status == ControlStatus::kOk);
    if (t >= 100.0) {
      const double used = c.state().yaw_rate_used_rps - p.r;
      o.used_error_rms_rps += used * used;
      o.measured_error_rms_rps += (r_measured - p.r) * (r_measured - p.r);
      const double e = wrap_pi(p.psi - ref.psi);
      o.heading_error_rms_rad += e * e;
      ++n;
    }
    p.step(out.rudder_rad);
  }
  o.used_error_rms_rps = std::sqrt(o.used_error_rms_rps / n);
  o.measured_error_rms_rps = std::sqrt(o.measured_error_rms_rps / n);
  o.heading_error_rms_rad = std::sqrt(o.heading_error_rms_rad / n);
  return o;
}

}  // namespace

TEST(SteeringController, TheRateObserverIsOnInTheTunedLawOffInThePapersAndRefusesANegativeGain) {
  DOUBLES_EQUAL(3.0, tuned.config().rate_observer_gain_per_s, 1e-6);
  DOUBLES_EQUAL(3.0, tuned.config().rate_observer_adaptation_weight, 1e-6);
  DOUBLES_EQUAL(0.0, paper.config().rate_observer_gain_per_s, 0.0);
  DOUBLES_EQUAL(0.0, paper.config().rate_observer_adaptation_weight, 0.0);
  SteeringControllerConfig bad = SteeringControllerConfig::tuned();
  bad.rate_observer_gain_per_s = R(-1);
  CHECK(tuned.configure(bad) == ConfigError::kBadGain);
  bad = SteeringControllerConfig::tuned();
  bad.rate_observer_adaptation_weight = R(-1);
  CHECK(tuned.configure(bad) == ConfigError::kBadGain);
}

TEST(SteeringController, TheRateObserverUsesLessOfTheYawRateNoise) {
  const double sigma = 0.3 * 3.141592653589793 / 180.0;
  // The tuned law with the observer switched off, then on alone, then as tuned (L 3, w 3).
  SteeringControllerConfig cfg = SteeringControllerConfig::tuned();
  cfg.rate_observer_gain_per_s = R(0);
  cfg.rate_observer_adaptation_weight = R(0);
  SteeringController measured(cfg);
  const ObservedTurn off = fly_noisy_turn(measured, sigma);
  cfg.rate_observer_gain_per_s = R(3);
  SteeringController observer_only(cfg);
  const ObservedTurn alone = fly_noisy_turn(observer_only, sigma);
  SteeringController composite(SteeringControllerConfig::tuned());
  const ObservedTurn both = fly_noisy_turn(composite, sigma);
  std::printf(
      "\n  r used - true r RMS: measured %.5f, observer %.5f, observer + composite %.5f rad/s "
      "(noise %.5f); heading error RMS %.5f / %.5f / %.5f rad",
      off.used_error_rms_rps, alone.used_error_rms_rps, both.used_error_rms_rps,
      off.measured_error_rms_rps, off.heading_error_rms_rad, alone.heading_error_rms_rad,
      both.heading_error_rms_rad);
  // Without the observer the law uses the measurement itself.
  DOUBLES_EQUAL(off.measured_error_rms_rps, off.used_error_rms_rps, 1e-9);
  // With it, less than half of the noise (the model's bias is what it adds), and the same
  // with the network and b_hat adapting on the observer's error too (on this reduced model,
  // a steady turn, composite adaptation does not improve the estimate; on the 6-DOF
  // campaigns it helped at the transitions: docs/robustness.md, sessions 8 and 9).
  CHECK(alone.used_error_rms_rps < 0.5 * off.used_error_rms_rps);
  CHECK(both.used_error_rms_rps < 0.5 * off.used_error_rms_rps);
  CHECK(alone.heading_error_rms_rad < deg(0.5));
  CHECK(both.heading_error_rms_rad < deg(0.5));
  // The composite term acts: the weights differ from the observer-only law's.
  CHECK(std::fabs(static_cast<double>(composite.state().weight_norm) -
                  static_cast<double>(observer_only.state().weight_norm)) > 1e-4);
}
