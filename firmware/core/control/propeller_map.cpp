// Propeller map: T = count k_T n|n| and its inverse.
#include "firmware/core/control/propeller_map.hpp"

#include "firmware/core/control/nps_auv2_nominal.hpp"
#include "firmware/core/math.hpp"

namespace auv::core::inline AUV_CORE_VARIANT::control {

PropellerMapConfig PropellerMapConfig::nps_auv2() {
  PropellerMapConfig c;
  c.count = 2;
  c.thrust_coeff_n_per_rpm2 =
      math::div<SmallReal>(nps_auv2_nominal().thrust_coeff_total_n_per_rpm2, R(2));
  c.rpm_max = R(2450);
  return c;
}

PropellerMapConfig PropellerMapConfig::nps_auv2_stock() {
  PropellerMapConfig c = nps_auv2();
  c.rpm_max = R(1500);
  return c;
}

ConfigError PropellerMap::configure(const PropellerMapConfig& config) {
  if (!(math::is_finite(config.thrust_coeff_n_per_rpm2) &&
        config.thrust_coeff_n_per_rpm2 > RS(0))) {
    return ConfigError::kBadPlantData;
  }
  if (!(math::is_finite(config.rpm_max) && config.rpm_max > R(0))) {
    return ConfigError::kBadLimit;
  }
  if (config.count == 0) {
    return ConfigError::kBadPlantData;
  }
  config_ = config;
  total_coeff_ =
      math::mul<SmallReal>(static_cast<Real>(config.count), config.thrust_coeff_n_per_rpm2);
  return ConfigError::kOk;
}

Real PropellerMap::rpm_for_total_thrust(Real thrust_total_n) const {
  if (!(total_coeff_ > RS(0)) || !math::is_finite(thrust_total_n)) {
    return R(0);
  }
  const Real magnitude =
      math::sqrt(math::div<LargeReal>(math::abs(thrust_total_n), total_coeff_));  // n^2 first
  return math::sign(thrust_total_n) * math::min(magnitude, config_.rpm_max);
}

Real PropellerMap::total_thrust_for_rpm(Real rpm) const {
  if (!math::is_finite(rpm)) {
    return R(0);
  }
  const Real n = math::clamp(rpm, -config_.rpm_max, config_.rpm_max);
  return math::mul<Real>(math::mul<SmallReal>(total_coeff_, n), math::abs(n));
}

Real PropellerMap::max_total_thrust_n() const {
  return math::mul<Real>(math::mul<SmallReal>(total_coeff_, config_.rpm_max), config_.rpm_max);
}

}  // namespace auv::core::inline AUV_CORE_VARIANT::control
