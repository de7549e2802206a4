// Autopilot presets.
#include "firmware/core/autopilot/autopilot_config.hpp"

#if defined(AUV_CORE_FIXED)
#include "firmware/core/fixed/q_convert.hpp"
#endif

namespace auv::core::inline AUV_CORE_VARIANT {

AutopilotConfig AutopilotConfig::make(ControllerKind controller, GainPreset preset) {
  AutopilotConfig c;
  c.controller = controller;
  c.speed = preset == GainPreset::kPaper ? control::SpeedControllerConfig::paper()
                                         : control::SpeedControllerConfig::tuned();
  c.baseline_speed = control::BaselineSpeedConfig::nps_auv2();
  c.baseline_depth = control::BaselineDepthConfig::nps_auv2();
  c.baseline_heading = control::BaselineHeadingConfig::nps_auv2();
  c.use_propellers(control::PropellerMapConfig::nps_auv2());
  // The heading reference may not ask for more turn rate than the rudder gives: ~0.07
  // rad/s at 15 deg and 1.4 m/s (docs/vehicle-model.md), so 0.1 rad/s with margin for the
  // transient; the 30 m helix needs 0.06 rad/s.
  c.guidance.heading_reference.max_rate_rps = R(0.1);
  // The sideslip through the water apart from the current's part (crab_compensation.hpp):
  // filtered together (1 s) they rang the heading loop after every corner. Not for the
  // paper's gains, which fly the guidance as PAPER_NOTES reads it: their steering law
  // (K = 2.8) chatters on the sideslip's rate (rudder saturated 97 % of the spiral).
  const bool tuned_guidance =
      controller == ControllerKind::kBaseline || preset == GainPreset::kTuned;
  c.guidance.crab.sideslip_apart = tuned_guidance;
  // North and east through a complementary filter with the velocity over ground (0.1
  // rad/s): a MEMS INS's 0.5 m of position noise was ~0.05 rad of LOS heading command per
  // tick (docs/autopilot.md "Navigation pre-filters").
  c.guidance.position_filter_rps = tuned_guidance ? R(0.1) : R(0);
  // dz_d/dt steps where the closest point enters the helix (0 -> 0.095 m/s), and the diving
  // law's command filters differentiate the step twice: a one-tick stern-plane kick (570 deg
  // without a fin limit under the paper's conditions). 0.05 m/s^2 ramps it in 2 s. The
  // ramp's corners still step d2z_d/dt2 (a 2.6 rad stern command for one tick under the
  // paper's conditions, 0.01 s): the low-pass (0.5 s) bounds the jerk at 0.1 m/s^3.
  c.guidance.depth_rate_slew_mps2 = tuned_guidance ? R(0.05) : R(0);
  c.guidance.depth_rate_smoothing_s = tuned_guidance ? R(0.5) : R(0);
  // The heading reference takes the path's turn acceleration too (10 s low-pass): on the
  // spiral in the current, cross-track -15 % for both laws (docs/robustness.md, session 7).
  c.guidance.turn_accel_smoothing_s = tuned_guidance ? R(10) : R(0);
  // On a corner's short arc that asks for nearly the rudder's whole turn rate, the heading
  // reference aims at the course the path will have up to this much travel ahead
  // (GuidanceConfig::heading_lead_s), for the ANN: it follows its reference's rate closely
  // and is left behind where the rudder saturates, then runs out of the turn. The PID
  // overshoots its reference and needs none (with a lead it cut the corners by 0.2-0.4 m).
  // Swept on waypoints-3d (docs/autopilot.md "Corners"): every corner within its bound for
  // 1.5-2.5 s with the scenario's 2.75 s preview in its 0.3 m/s cross current.
  c.guidance.heading_lead_s =
      controller == ControllerKind::kAdaptive && preset == GainPreset::kTuned ? R(2) : R(0);
  if (preset == GainPreset::kPaper) {
    c.diving = control::DivingControllerConfig::paper();
    c.steering = control::SteeringControllerConfig::paper();
  } else {
    c.diving = control::DivingControllerConfig::tuned();
    c.steering = control::SteeringControllerConfig::tuned();
  }
  return c;
}

namespace {

/// A setup's float as Real: itself in the float build; in the fixed build converted from
/// its bit pattern with integer operations (no soft-float helper on a target without FPU).
Real from_setup(float value) {
#if defined(AUV_CORE_FIXED)
  return fixed::from_float<Real>(value);
#else
  return value;
#endif
}

}  // namespace

AutopilotConfig make_autopilot_config(const AutopilotSetup& setup) {
  AutopilotConfig c = AutopilotConfig::make(setup.controller, setup.gains);
  c.surge_ref_mps = from_setup(setup.surge_ref_mps);
  c.guidance.los.lookahead_factor = from_setup(setup.lookahead_factor);
  guidance::use_law(c.guidance, setup.guidance_law);
  c.guidance.corner_radius_m = from_setup(setup.corner_radius_m);
  c.guidance.turn_preview_s = from_setup(setup.turn_preview_s);
  if (setup.stock_propellers) {
    c.use_propellers(control::PropellerMapConfig::nps_auv2_stock());
  }
  return c;
}

void AutopilotConfig::use_propellers(const control::PropellerMapConfig& map) {
  propellers = map;
  limits.rpm_limit = map.rpm_max;
  control::PropellerMap pm;
  const Real thrust_max =
      pm.configure(map) == control::ConfigError::kOk ? pm.max_total_thrust_n() : R(0);
  speed.thrust_max_n = thrust_max;
  speed.thrust_min_n = -thrust_max;
  baseline_speed.pid.output_max = thrust_max;
  baseline_speed.pid.output_min = -thrust_max;
  baseline_speed.pid.integral_limit = thrust_max;
}

void AutopilotConfig::use_period(Real control_period_s) {
  period_s = control_period_s;
  diving.filter_time_constant_s = R(2) * control_period_s;
}

}  // namespace auv::core::inline AUV_CORE_VARIANT
