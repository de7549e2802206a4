// The autopilot step.
#include "firmware/core/autopilot/autopilot.hpp"

#include "firmware/contract/contract.hpp"
#include "firmware/core/math.hpp"

namespace auv::core::inline AUV_CORE_VARIANT {
namespace {

bool finite(const NavSample& n) {
  return math::all_finite({n.north_m, n.east_m, n.depth_m, n.roll_rad, n.pitch_rad, n.yaw_rad,
                           n.surge_mps, n.sway_mps, n.heave_mps, n.roll_rate_rps, n.pitch_rate_rps,
                           n.yaw_rate_rps, n.ground_north_mps, n.ground_east_mps,
                           n.ground_down_mps});
}

}  // namespace

AutopilotError Autopilot::configure(const AutopilotConfig& config) {
  if (!(config.period_s > R(0))) {
    return AutopilotError::kBadPeriod;
  }
  if (!(config.surge_ref_mps > R(0))) {
    return AutopilotError::kBadSpeedRef;
  }
  // Validate everything before touching any member: all or nothing.
  if (guidance::validate(config.guidance) != guidance::GuidanceError::kOk) {
    return AutopilotError::kBadGuidance;
  }
  if (control::validate(config.speed) != control::ConfigError::kOk) {
    return AutopilotError::kBadSpeedController;
  }
  if (control::validate(config.diving) != control::ConfigError::kOk) {
    return AutopilotError::kBadDivingController;
  }
  if (control::validate(config.steering) != control::ConfigError::kOk) {
    return AutopilotError::kBadSteeringController;
  }
  control::BaselineSpeed bs;
  control::BaselineDepth bd;
  control::BaselineHeading bh;
  if (bs.configure(config.baseline_speed) != control::ConfigError::kOk ||
      bd.configure(config.baseline_depth) != control::ConfigError::kOk ||
      bh.configure(config.baseline_heading) != control::ConfigError::kOk) {
    return AutopilotError::kBadBaseline;
  }
  control::PropellerMap pm;
  if (pm.configure(config.propellers) != control::ConfigError::kOk) {
    return AutopilotError::kBadPropellers;
  }
  // A law allowed more thrust than the propellers give would never see its saturation
  // (and would not freeze its adaptation): refuse it (AutopilotConfig::use_propellers).
  const Real thrust_margin = R(1.001) * pm.max_total_thrust_n();
  if (config.speed.thrust_max_n > thrust_margin || config.speed.thrust_min_n < -thrust_margin ||
      config.baseline_speed.pid.output_max > thrust_margin ||
      config.baseline_speed.pid.output_min < -thrust_margin) {
    return AutopilotError::kThrustAboveMap;
  }
  config_ = config;
  // Validated above: none of these can refuse.
  const guidance::GuidanceError guidance = guidance_.configure(config.guidance);
  const control::ConfigError speed = speed_.configure(config.speed);
  const control::ConfigError diving = diving_.configure(config.diving);
  const control::ConfigError steering = steering_.configure(config.steering);
  AUV_EXPECTS(guidance == guidance::GuidanceError::kOk && speed == control::ConfigError::kOk &&
              diving == control::ConfigError::kOk && steering == control::ConfigError::kOk);
  baseline_speed_ = bs;
  baseline_depth_ = bd;
  baseline_heading_ = bh;
  propellers_ = pm;
  shaper_.configure(config.limits);
  configured_ = true;
  has_path_ = false;
  reset();
  return AutopilotError::kOk;
}

AutopilotError Autopilot::set_path(std::span<const guidance::PathSegment> segments) {
  if (!configured_) {
    return AutopilotError::kNotConfigured;
  }
  if (guidance_.set_path(segments) != guidance::GuidanceError::kOk) {
    has_path_ = false;
    return AutopilotError::kBadPath;
  }
  has_path_ = true;
  reset();
  return AutopilotError::kOk;
}

AutopilotError Autopilot::switch_path(std::span<const guidance::PathSegment> segments) {
  if (!configured_ || !has_path_) {
    return AutopilotError::kNotConfigured;
  }
  if (guidance_.set_path(segments) != guidance::GuidanceError::kOk) {
    return AutopilotError::kBadPath;  // the guidance checked first: the old path stands
  }
  return AutopilotError::kOk;
}

AutopilotError Autopilot::continue_path(std::span<const guidance::PathSegment> segments,
                                        Real& dropped_progress_m) {
  if (!configured_ || !has_path_) {
    return AutopilotError::kNotConfigured;
  }
  if (guidance_.continue_path(segments, dropped_progress_m) != guidance::GuidanceError::kOk) {
    return AutopilotError::kBadPath;
  }
  return AutopilotError::kOk;
}

void Autopilot::shift_origin(std::int32_t north_m, std::int32_t east_m) {
  guidance_.shift_origin(north_m, east_m);
}

AutopilotError Autopilot::check_path(std::span<const guidance::PathSegment> segments) const {
  if (!configured_) {
    return AutopilotError::kNotConfigured;
  }
  return guidance_.check_path(segments) == guidance::GuidanceError::kOk ? AutopilotError::kOk
                                                                        : AutopilotError::kBadPath;
}

AutopilotError Autopilot::set_surge_ref(Real surge_ref_mps) {
  if (!configured_) {
    return AutopilotError::kNotConfigured;
  }
  if (!(surge_ref_mps > R(0)) || !math::is_finite(surge_ref_mps)) {
    return AutopilotError::kBadSpeedRef;
  }
  config_.surge_ref_mps = surge_ref_mps;
  return AutopilotError::kOk;
}

void Autopilot::reset() {
  reset(last_.command);
}

void Autopilot::reset(const ActuatorCommand& current) {
  guidance_.reset();
  speed_.reset();
  diving_.reset();
  steering_.reset();
  baseline_speed_.reset();
  baseline_depth_.reset();
  baseline_heading_.reset();
  shaper_.reset(current);
  last_ = AutopilotOutput{};
  last_.command = current;
}

Autopilot::LawOutput Autopilot::run_adaptive(const NavSample& nav,
                                             const guidance::GuidanceOutput& g,
                                             AutopilotTelemetry& t) {
  const Real dt = config_.period_s;
  control::SpeedController::Inputs uin;
  uin.surge_mps = nav.surge_mps;
  uin.surge_ref_mps = config_.surge_ref_mps;
  uin.rudder_rad = last_.command.rudder_rad;  // applied (shaped) the tick before
  uin.stern_plane_rad = last_.command.stern_rad;
  const auto speed = speed_.update(uin, dt);
  control::DivingController::Inputs din;
  din.depth_m = nav.depth_m;
  din.depth_ref_m = g.depth_desired_m;
  din.depth_ref_rate_mps = g.depth_rate_desired_mps;
  din.pitch_rad = nav.pitch_rad;
  din.pitch_rate_rps = nav.pitch_rate_rps;
  din.surge_mps = nav.surge_mps;
  din.pitch_offset_rad = g.vertical_crab_rad;
  din.depth_rate_mps = nav.ground_down_mps;
  const auto dive = diving_.update(din, dt);
  control::SteeringController::Inputs sin;
  sin.heading_rad = nav.yaw_rad;
  sin.heading_ref_rad = g.heading_ref_rad;
  sin.heading_ref_rate_rps = g.heading_rate_ref_rps;
  sin.heading_ref_accel_rps2 = g.heading_accel_ref_rps2;
  sin.yaw_rate_rps = nav.yaw_rate_rps;
  sin.surge_mps = nav.surge_mps;
  sin.sway_mps = nav.sway_mps;
  const auto steer = steering_.update(sin, dt);

  t.speed_weight_norm = speed_.state().weight_norm;
  t.diving_w1_norm = diving_.state().w1_norm;
  t.diving_w2_norm = diving_.state().w2_norm;
  t.steering_weight_norm = steering_.state().weight_norm;
  t.steering_b_hat = steering_.state().b_hat_rps2_per_rad;
  t.pitch_command_rad = diving_.state().pitch_command_rad;
  t.thrust_saturated = speed.saturated;
  t.stern_saturated = dive.saturated;
  t.rudder_saturated = steer.saturated;
  return {speed.thrust_n, dive.stern_plane_rad, steer.rudder_rad};
}

Autopilot::LawOutput Autopilot::run_baseline(const NavSample& nav,
                                             const guidance::GuidanceOutput& g,
                                             AutopilotTelemetry& t) {
  const Real dt = config_.period_s;
  control::BaselineSpeed::Inputs sp;
  sp.surge_mps = nav.surge_mps;
  sp.surge_ref_mps = config_.surge_ref_mps;
  const auto speed = baseline_speed_.update(sp, dt);
  control::BaselineDepth::Inputs dp;
  dp.depth_m = nav.depth_m;
  dp.depth_ref_m = g.depth_desired_m;
  dp.depth_ref_rate_mps = g.depth_rate_desired_mps;
  dp.depth_rate_mps = nav.ground_down_mps;
  dp.pitch_rad = nav.pitch_rad;
  dp.pitch_rate_rps = nav.pitch_rate_rps;
  dp.surge_mps = nav.surge_mps;
  dp.pitch_offset_rad = g.vertical_crab_rad;
  const auto dive = baseline_depth_.update(dp, dt);
  control::BaselineHeading::Inputs hd;
  hd.heading_rad = nav.yaw_rad;
  hd.heading_ref_rad = g.heading_ref_rad;
  hd.heading_ref_rate_rps = g.heading_rate_ref_rps;
  hd.yaw_rate_rps = nav.yaw_rate_rps;
  const auto steer = baseline_heading_.update(hd, dt);
  t.pitch_command_rad = baseline_depth_.state().pitch_command_rad;
  t.thrust_saturated = speed.saturated;
  t.stern_saturated = dive.saturated;
  t.rudder_saturated = steer.saturated;
  return {speed.thrust_n, dive.stern_plane_rad, steer.rudder_rad};
}

AutopilotOutput Autopilot::step(const NavSample& nav) {
  if (!ready()) {
    return AutopilotOutput{};
  }
  if (!nav.valid || !finite(nav)) {
    AutopilotOutput held = last_;
    held.status = AutopilotStatus::kInvalidInput;
    return held;
  }
  guidance::GuidanceInputs gin;
  gin.position = {nav.north_m, nav.east_m, nav.depth_m};
  gin.heading_rad = nav.yaw_rad;
  gin.yaw_rate_rps = nav.yaw_rate_rps;
  gin.ground_north_mps = nav.ground_north_mps;
  gin.ground_east_mps = nav.ground_east_mps;
  gin.surge_mps = nav.surge_mps;
  gin.sway_mps = nav.sway_mps;
  const guidance::GuidanceOutput g = guidance_.update(gin, config_.period_s);

  AutopilotOutput out;
  AutopilotTelemetry& t = out.telemetry;
  const LawOutput law = config_.controller == ControllerKind::kAdaptive ? run_adaptive(nav, g, t)
                                                                        : run_baseline(nav, g, t);
  const Real rpm = propellers_.rpm_for_total_thrust(law.thrust_n);
  const ShapedCommand shaped =
      shaper_.shape(ActuatorCommand{rpm, rpm, law.rudder_rad, law.stern_rad}, config_.period_s);
  out.command = shaped.command;

  t.cross_track_m = g.cross_track_m;
  t.vertical_track_m = g.vertical_track_m;
  t.speed_error_mps = nav.surge_mps - config_.surge_ref_mps;
  t.heading_error_rad = math::wrap_pi(nav.yaw_rad - g.heading_ref_rad);
  t.course_desired_rad = g.course_desired_rad;
  t.heading_desired_rad = g.heading_desired_rad;
  t.heading_ref_rad = g.heading_ref_rad;
  t.heading_rate_ref_rps = g.heading_rate_ref_rps;
  t.depth_desired_m = g.depth_desired_m;
  t.depth_rate_desired_mps = g.depth_rate_desired_mps;
  t.surge_ref_mps = config_.surge_ref_mps;
  t.crab_rad = g.crab_rad;
  t.progress_m = g.progress_m;
  t.thrust_n = law.thrust_n;
  t.complete = g.complete;
  t.segment_index = static_cast<std::uint8_t>(g.segment_index);
  // Saturated = at an amplitude limit, the law's or the shaper's, for all three alike
  // (slewing at the rate limit is not saturation).
  const Real fin_limit = config_.limits.fin_limit_rad;
  t.rudder_saturated = t.rudder_saturated || math::abs(out.command.rudder_rad) >= fin_limit;
  t.stern_saturated = t.stern_saturated || math::abs(out.command.stern_rad) >= fin_limit;
  t.thrust_saturated =
      t.thrust_saturated || math::abs(out.command.rpm_port) >= config_.limits.rpm_limit;
  out.status = g.complete ? AutopilotStatus::kComplete : AutopilotStatus::kOk;
  last_ = out;
  return out;
}

}  // namespace auv::core::inline AUV_CORE_VARIANT
