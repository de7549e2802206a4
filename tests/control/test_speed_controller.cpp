// SpeedController (paper Sec. 3.1) flown at 0.1 s against m du/dt = X_uu u|u| + X + d_u
// with a constant unknown disturbance and a 20 % heavier vehicle than the controller knows.
#include <CppUTest/TestHarness.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "firmware/core/control/speed_controller.hpp"
#include "reduced_models.hpp"

using auv::core::R;
using auv::core::Real;
using namespace auv::core::control;
using namespace control_test;

namespace {

constexpr double kUd = 1.8;
constexpr double kDisturbanceN = -60.0;  // e.g. drag of an unmodelled payload

SurgePlant mismatched_plant(double u0) {
  const Nominal n;
  return SurgePlant{1.2 * n.m_u, n.x_uu, kDisturbanceN, u0};
}

Real step(SpeedController& c, double u, double ud) {
  const auto out = c.update({static_cast<Real>(u), static_cast<Real>(ud), R(0)}, R(0.1));
  CHECK(out.status == ControlStatus::kOk);
  return out.thrust_n;
}

// Equilibrium of eqs. 7 and 11 (continuous and Euler alike): dW = 0 gives W = Phi e / lambda,
// so f_hat = |Phi|^2 e / lambda; du/dt = 0 gives m_nom (f_hat + k e) = X_uu u^2 + d. Hence
// e = (X_uu u^2 + d) / (m_nom (k + |Phi(u)|^2 / lambda)); the true mass drops out.
double expected_steady_error(const SpeedController& c, double u) {
  const Nominal n;
  const auto phi = c.network().basis({static_cast<Real>(u)});
  double phi2 = 0.0;
  for (const Real p : phi)
    phi2 += static_cast<double>(p) * p;
  const auto& cfg = c.config();
  const double f_nominal = (n.x_uu * u * u + kDisturbanceN) / cfg.surge_mass_kg;
  return f_nominal / (cfg.feedback_gain_per_s + phi2 / cfg.leakage_s);
}

// Flies `c` for `steps` periods with the fins moving as a square wave between 0 and
// `fin_rad` (period 2 s, both fins), the plant dragged by them with the nominal X_dd;
// returns the standard deviation of the true speed over the second half (the network's
// slow convergence on the constant disturbance is in the mean, not in it).
double speed_sd_with_moving_fins(SpeedController& c, double fin_rad, int steps) {
  const double x_dd = auv::core::control::nps_auv2_nominal().fin_drag_n_per_mps2_rad2;
  SurgePlant plant = mismatched_plant(kUd);
  double sum = 0.0;
  double sum2 = 0.0;
  int count = 0;
  for (int k = 0; k < steps; ++k) {
    const double fin = (k / 10) % 2 == 0 ? 0.0 : fin_rad;
    SpeedController::Inputs in{static_cast<Real>(plant.u), static_cast<Real>(kUd), R(0)};
    in.rudder_rad = static_cast<Real>(fin);
    in.stern_plane_rad = static_cast<Real>(fin);
    const auto out = c.update(in, R(0.1));
    CHECK(out.status == ControlStatus::kOk);
    plant.disturbance_n = kDisturbanceN + x_dd * plant.u * std::fabs(plant.u) * 2.0 * fin * fin;
    plant.step(out.thrust_n);
    if (k >= steps / 2) {
      sum += plant.u;
      sum2 += plant.u * plant.u;
      ++count;
    }
  }
  const double mean = sum / count;
  return std::sqrt(std::max(0.0, sum2 / count - mean * mean));
}

// Mean of the true speed error over the last half of `steps` periods while the controller
// sees the surge with white noise of `sigma_mps` (a fixed seed).
double mean_error_with_surge_noise(SpeedController& c, double sigma_mps, int steps) {
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, sigma_mps);
  SurgePlant plant = mismatched_plant(kUd);
  double sum = 0.0;
  int count = 0;
  for (int k = 0; k < steps; ++k) {
    plant.step(step(c, plant.u + noise(rng), kUd));
    if (k >= steps / 2) {
      sum += plant.u - kUd;
      ++count;
    }
  }
  return sum / count;
}

}  // namespace

TEST_GROUP(SpeedController) {
  SpeedController c{SpeedControllerConfig::paper()};
};

TEST(SpeedController, PaperPresetMapsThePaperGains) {
  CHECK(c.configured());
  DOUBLES_EQUAL(2.5, c.config().feedback_gain_per_s, 0.0);
  DOUBLES_EQUAL(1.8, c.config().adaptation_gain, 1e-7);
  DOUBLES_EQUAL(1.2, c.config().leakage_s, 1e-7);
  DOUBLES_EQUAL(6023.3, c.config().surge_mass_kg, 0.5);
  DOUBLES_EQUAL(525.4, c.config().thrust_max_n, 0.3);
  DOUBLES_EQUAL(0.0, c.network().weight_norm(), 0.0);  // W0 = 0
}

TEST(SpeedController, TooSlowGivesForwardThrustTooFastGivesReverse) {
  CHECK(step(c, 1.7, kUd) > R(0));
  c.reset();
  CHECK(step(c, 1.9, kUd) < R(0));
}

TEST(SpeedController, ConvergesToTheSigmaModificationEquilibriumDespiteMassAndDisturbance) {
  SurgePlant plant = mismatched_plant(1.5);
  for (int k = 0; k < 2000; ++k)
    plant.step(step(c, plant.u, kUd));
  const double expected = expected_steady_error(c, plant.u);
  // ~ -0.0113 m/s: the price of the leakage, a third of what k_u alone would leave (-0.040/2.5).
  CHECK(expected < -0.005 && expected > -0.02);
  DOUBLES_EQUAL(expected, plant.u - kUd, 5e-4);
  DOUBLES_EQUAL(expected, c.state().error_mps, 5e-4);
}

TEST(SpeedController, TunedPresetLeavesAQuarterOfThePaperSteadyError) {
  SpeedController tuned(SpeedControllerConfig::tuned());
  SurgePlant plant = mismatched_plant(1.5);
  for (int k = 0; k < 2000; ++k)
    plant.step(step(tuned, plant.u, kUd));
  const double expected = expected_steady_error(tuned, plant.u);
  CHECK(std::fabs(expected) < 0.3 * std::fabs(expected_steady_error(c, kUd)));
  DOUBLES_EQUAL(expected, plant.u - kUd, 3e-4);
}

TEST(SpeedController, NetworkCarriesItsEquilibriumShareOfTheDrag) {
  SurgePlant plant = mismatched_plant(1.5);
  for (int k = 0; k < 2000; ++k)
    plant.step(step(c, plant.u, kUd));
  // At equilibrium f_hat = |Phi|^2 e / lambda and k e + f_hat = f_n = (X_uu u^2 + d)/m_nom,
  // so f_hat = f_n (|Phi|^2/lambda) / (k + |Phi|^2/lambda): with the paper's lambda = 1.2
  // the network carries only ~29 % of f_n (-0.040 m/s^2); the rest is held by k_u e.
  const auto phi = c.network().basis({static_cast<Real>(plant.u)});
  double phi2 = 0.0;
  for (const Real p : phi)
    phi2 += static_cast<double>(p) * p;
  const double share = (phi2 / 1.2) / (2.5 + phi2 / 1.2);
  const double f_nominal = (Nominal().x_uu * plant.u * plant.u + kDisturbanceN) / 6023.3;
  CHECK(share > 0.2 && share < 0.4);
  DOUBLES_EQUAL(share * f_nominal, c.state().f_hat_mps2, 0.05 * std::fabs(share * f_nominal));
}

TEST(SpeedController, FromRestThrustStaysWithinLimitsAndSpeedRisesAsFastAsFullThrustAllows) {
  SurgePlant plant = mismatched_plant(0.0);
  double u_at_30s = 0.0;
  double u_max = 0.0;
  for (int k = 0; k < 1200; ++k) {
    const Real thrust = step(c, plant.u, kUd);
    CHECK(thrust <= c.config().thrust_max_n && thrust >= c.config().thrust_min_n);
    CHECK(std::isfinite(thrust));
    plant.step(thrust);
    u_max = std::max(u_max, plant.u);
    if (k == 299)
      u_at_30s = plant.u;
  }
  // Full thrust 525.4 N on 7228 kg against drag and -60 N reaches 1.75 m/s after 31.5 s
  // (integral of m du / (465.4 - 55.43 u^2)): at 30 s it cannot be there yet.
  CHECK(u_at_30s < 1.75);
  CHECK(u_at_30s > 1.6);
  DOUBLES_EQUAL(kUd, plant.u, 0.02);
  CHECK(u_max < kUd + 0.02);  // no overshoot: adaptation was frozen during the long saturation
}

TEST(SpeedController, AdaptationIsFrozenWhileTheThrustSaturates) {
  for (int k = 0; k < 50; ++k) {
    (void)step(c, 0.0, kUd);  // 1.8 m/s short: X_unsat = 6023 * 4.5 = 27 kN >> 525 N
    CHECK(c.state().saturated);
    DOUBLES_EQUAL(0.0, c.state().adaptation_scale, 0.0);
  }
  DOUBLES_EQUAL(0.0, c.network().weight_norm(), 0.0);
  (void)step(c, 1.79, kUd);  // unsaturated: adaptation resumes
  CHECK_FALSE(c.state().saturated);
  CHECK(c.network().weight_norm() > 0.0f);
}

TEST(SpeedController, ReducedAdaptationWhileSaturatedScalesTheGain) {
  SpeedControllerConfig reduced = SpeedControllerConfig::paper();
  reduced.saturated_adaptation_scale = R(0.25);
  SpeedController a(reduced);
  SpeedControllerConfig quarter = SpeedControllerConfig::paper();
  quarter.adaptation_gain = R(0.25) * quarter.adaptation_gain;
  quarter.thrust_max_n = R(1e6);
  quarter.thrust_min_n = R(-1e6);
  SpeedController b(quarter);
  (void)step(a, 0.5, kUd);  // saturated in a, not in b; first step: same phi, same error
  (void)step(b, 0.5, kUd);
  CHECK(a.state().saturated);
  CHECK_FALSE(b.state().saturated);
  DOUBLES_EQUAL(b.network().weight_norm(), a.network().weight_norm(), 1e-7);
  CHECK(a.network().weight_norm() > 0.0f);
}

TEST(SpeedController, WeightsStayInsideTheirBoundUnderAPersistentDisturbance) {
  SpeedControllerConfig cfg = SpeedControllerConfig::paper();
  cfg.network.weight_bound = R(0.01);  // far below the 0.07 m/s^2 the disturbance needs
  SpeedController small(cfg);
  const Nominal n;
  SurgePlant plant{1.2 * n.m_u, n.x_uu, -250.0, 1.8};
  for (int k = 0; k < 3000; ++k) {
    plant.step(step(small, plant.u, kUd));
    CHECK(small.network().weight_norm() <= 0.01f * 1.0001f);
  }
  DOUBLES_EQUAL(0.01, small.network().weight_norm(), 1e-4);  // the projection is active
  // What the network cannot carry falls to k_u: e = (f - |Phi|^2-ish f_hat) / k_u stays bounded.
  const double f_nominal = (n.x_uu * kUd * kUd - 250.0) / cfg.surge_mass_kg;
  CHECK(std::fabs(plant.u - kUd) < std::fabs(f_nominal) / cfg.feedback_gain_per_s);
}

TEST(SpeedController, NoNanFromRestOrForHugeFiniteInputs) {
  const Real inputs[][3] = {{R(0), R(0), R(0)},
                            {R(0), R(1.8), R(0)},
                            {R(1e30), R(-1e30), R(1e30)},
                            {R(-50), R(50), R(-1e20)},
                            {R(3.4e38), R(0), R(0)}};
  for (const auto& in : inputs) {
    for (int k = 0; k < 20; ++k) {
      const auto out = c.update({in[0], in[1], in[2]}, R(0.1));
      CHECK(std::isfinite(out.thrust_n));
      CHECK(out.thrust_n <= c.config().thrust_max_n && out.thrust_n >= c.config().thrust_min_n);
      CHECK(std::isfinite(c.state().f_hat_mps2));
      CHECK(std::isfinite(c.network().weight_norm()));
    }
  }
}

TEST(SpeedController, NonFiniteInputOrBadStepHoldsTheLastOutputAndState) {
  const Real first = step(c, 1.7, kUd);
  const Real norm = c.network().weight_norm();
  auto out = c.update({std::nanf(""), R(1.8), R(0)}, R(0.1));
  CHECK(out.status == ControlStatus::kInvalidInput);
  DOUBLES_EQUAL(first, out.thrust_n, 0.0);
  out = c.update({R(1.7), R(1.8), R(0)}, R(0));
  CHECK(out.status == ControlStatus::kInvalidTimeStep);
  DOUBLES_EQUAL(first, out.thrust_n, 0.0);
  DOUBLES_EQUAL(norm, c.network().weight_norm(), 0.0);
}

TEST(SpeedController, ResetRestoresTheInitialState) {
  SurgePlant plant = mismatched_plant(1.0);
  for (int k = 0; k < 300; ++k)
    plant.step(step(c, plant.u, kUd));
  CHECK(c.network().weight_norm() > 0.0f);
  c.reset();
  DOUBLES_EQUAL(0.0, c.network().weight_norm(), 0.0);
  DOUBLES_EQUAL(0.0, c.state().f_hat_mps2, 0.0);
  SpeedController fresh(SpeedControllerConfig::paper());
  DOUBLES_EQUAL(step(fresh, 1.3, kUd), step(c, 1.3, kUd), 0.0);
}

TEST(SpeedController, TunedPresetFeedsTheFinDragOfTheAppliedFinsForward) {
  SpeedController tuned(SpeedControllerConfig::tuned());
  SpeedControllerConfig without_cfg = SpeedControllerConfig::tuned();
  without_cfg.fin_drag_n_per_mps2_rad2 = R(0);
  SpeedController without(without_cfg);
  // First step from reset: the same basis and error, so the thrusts differ by the drag of
  // the fins alone, -X_dd u|u| (0.3^2 + 0.1^2) = 143.96 * 3.24 * 0.1 ~ 46.6 N.
  SpeedController::Inputs in{R(1.8), R(1.8), R(0)};
  in.rudder_rad = R(0.3);
  in.stern_plane_rad = R(-0.1);
  const Real with_fins = tuned.update(in, R(0.1)).thrust_n;
  const Real plain = without.update(in, R(0.1)).thrust_n;
  const double x_dd = auv::core::control::nps_auv2_nominal().fin_drag_n_per_mps2_rad2;
  DOUBLES_EQUAL(-x_dd * 1.8 * 1.8 * 0.1, with_fins - plain, 0.01);
  DOUBLES_EQUAL(143.96, -x_dd, 0.01);
  CHECK(SpeedControllerConfig::paper().fin_drag_n_per_mps2_rad2 == R(0));  // the paper's law
}

TEST(SpeedController, FinDragFedForwardHoldsTheSpeedWhileTheFinsWork) {
  SpeedController tuned(SpeedControllerConfig::tuned());
  SpeedControllerConfig without_cfg = SpeedControllerConfig::tuned();
  without_cfg.fin_drag_n_per_mps2_rad2 = R(0);
  SpeedController without(without_cfg);
  // Fins swinging 0 <-> 0.3 rad every second: ~84 N of drag on and off (both fins).
  const double sd_with = speed_sd_with_moving_fins(tuned, 0.3, 3000);
  const double sd_without = speed_sd_with_moving_fins(without, 0.3, 3000);
  std::printf(
      "\n  fins 0 <-> 0.3 rad: speed standard deviation %.5f m/s fed forward, %.5f m/s "
      "without",
      sd_with, sd_without);
  CHECK(sd_without > 0.001);  // the disturbance is felt without the term
  CHECK(sd_with < 0.1 * sd_without);
}

TEST(SpeedController, TunedBasisSeesTheSurgeLowPassed) {
  SpeedController tuned(SpeedControllerConfig::tuned());
  DOUBLES_EQUAL(0.5, tuned.config().basis_surge_time_constant_s, 0.0);
  (void)step(tuned, 1.8, kUd);
  DOUBLES_EQUAL(1.8, tuned.state().basis_surge_mps, 1e-6);  // starts at the first sample
  (void)step(tuned, 2.4, kUd);                              // one noisy sample, 0.6 m/s off
  DOUBLES_EQUAL(1.8 + 0.6 * 0.1 / 0.6, tuned.state().basis_surge_mps, 1e-5);
  (void)step(c, 1.8, kUd);
  (void)step(c, 2.4, kUd);
  DOUBLES_EQUAL(2.4, c.state().basis_surge_mps, 1e-6);  // paper(): the measured u
}

TEST(SpeedController, LowPassedBasisTakesTheNoiseBiasOutOfTheSteadySpeed) {
  // Phi(u + n) e_u correlates the surge noise n with itself: the weights settle on a
  // biased estimate and the true speed sits off the noise-free equilibrium.
  SpeedControllerConfig raw_cfg = SpeedControllerConfig::tuned();
  raw_cfg.basis_surge_time_constant_s = R(0);
  SpeedController raw(raw_cfg);
  SpeedController tuned(SpeedControllerConfig::tuned());
  const double reference = mean_error_with_surge_noise(tuned, 0.0, 12000);
  const double bias_raw = mean_error_with_surge_noise(raw, 0.03, 12000) - reference;
  const double bias_low_passed = mean_error_with_surge_noise(tuned, 0.03, 12000) - reference;
  std::printf("\n  3 cm/s surge noise: mean speed bias %.5f m/s raw basis, %.5f m/s low-passed",
              bias_raw, bias_low_passed);
  CHECK(std::fabs(bias_raw) > 5e-4);
  CHECK(std::fabs(bias_low_passed) < 0.5 * std::fabs(bias_raw));
}

TEST(SpeedController, InvalidConfigurationIsRefused) {
  SpeedControllerConfig bad = SpeedControllerConfig::paper();
  bad.thrust_min_n = bad.thrust_max_n;
  CHECK(c.configure(bad) == ConfigError::kBadLimit);
  bad = SpeedControllerConfig::paper();
  bad.surge_mass_kg = R(0);
  CHECK(c.configure(bad) == ConfigError::kBadPlantData);
  bad = SpeedControllerConfig::paper();
  bad.network.widths[0] = R(0);
  CHECK(c.configure(bad) == ConfigError::kBadNetwork);
  bad = SpeedControllerConfig::paper();
  bad.saturated_adaptation_scale = R(2);
  CHECK(c.configure(bad) == ConfigError::kBadGain);
  bad = SpeedControllerConfig::paper();
  bad.basis_surge_time_constant_s = R(-0.5);
  CHECK(c.configure(bad) == ConfigError::kBadGain);
  bad = SpeedControllerConfig::paper();
  bad.fin_drag_n_per_mps2_rad2 = R(10);  // a fin that pushes
  CHECK(c.configure(bad) == ConfigError::kBadPlantData);
  DOUBLES_EQUAL(2.5, c.config().feedback_gain_per_s, 0.0);  // the old one is kept
  SpeedController never;
  CHECK(never.update({R(1), R(1), R(0)}, R(0.1)).status == ControlStatus::kNotConfigured);
}
