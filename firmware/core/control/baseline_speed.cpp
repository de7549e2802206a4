// Baseline PI speed autopilot.
#include "firmware/core/control/baseline_speed.hpp"

#include "firmware/core/control/law_support.hpp"
#include "firmware/core/control/nps_auv2_nominal.hpp"
#include "firmware/core/control/propeller_map.hpp"
#include "firmware/core/math.hpp"

namespace auv::core::inline AUV_CORE_VARIANT::control {

BaselineSpeedConfig BaselineSpeedConfig::nps_auv2() {
  const NpsAuv2Nominal n = nps_auv2_nominal();
  const Real u = n.design_speed_mps;
  const Real slope = R(2) * math::abs(n.surge_drag_n_per_mps2) * u;  // d(drag)/du ~199.6
  const Real omega = R(0.3);
  const Real zeta = R(0.85);
  PropellerMap map;
  const Real thrust_max = map.configure(PropellerMapConfig::nps_auv2()) == ConfigError::kOk
                              ? map.max_total_thrust_n()
                              : R(0);
  BaselineSpeedConfig c;
  // m s^2 + (slope + kp) s + ki = m (s^2 + 2 zeta omega s + omega^2).
  c.pid.kp = math::max(R(0), R(2) * zeta * omega * n.surge_mass_kg - slope);  // ~2872 N/(m/s)
  c.pid.ki = omega * omega * n.surge_mass_kg;                                 // ~542 N/(m s)
  c.pid.kd = R(0);
  c.pid.integral_limit = thrust_max;
  c.pid.output_min = -thrust_max;
  c.pid.output_max = thrust_max;
  return c;
}

ConfigError BaselineSpeed::configure(const Config& config) {
  const ConfigError error = pid_.configure(config.pid);
  if (error != ConfigError::kOk) {
    return error;
  }
  config_ = config;
  configured_ = true;
  reset();
  return ConfigError::kOk;
}

void BaselineSpeed::reset() {
  pid_.reset();
  state_ = State{};
  last_ = Output{};
  last_.status = configured_ ? ControlStatus::kOk : ControlStatus::kNotConfigured;
}

BaselineSpeed::Output BaselineSpeed::update(const Inputs& in, Real dt_s) {
  if (const ControlStatus pre = precheck<2>(configured_, dt_s, {in.surge_mps, in.surge_ref_mps});
      pre != ControlStatus::kOk) {
    return held(last_, pre);
  }
  Output out = last_;
  const Real error = limit(in.surge_mps, kMaxSpeedMps) - limit(in.surge_ref_mps, kMaxSpeedMps);
  const Real thrust = pid_.update(-error, R(0), R(0), dt_s);
  state_.error_mps = error;
  state_.pid = pid_.state();
  out.thrust_n = thrust;
  out.saturated = pid_.state().saturated;
  out.status = ControlStatus::kOk;
  last_ = out;
  return out;
}

}  // namespace auv::core::inline AUV_CORE_VARIANT::control
