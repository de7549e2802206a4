// Actuator saturation and first-order, rate-limited dynamics.
#include "host_sim/plant/actuators.hpp"

#include <algorithm>

namespace auv::sim {

ActuatorCommand saturate(const ActuatorCommand& cmd, const ActuatorLimits& lim) {
  ActuatorCommand out;
  out.rudder_rad = std::clamp(cmd.rudder_rad, -lim.fin_limit_rad, lim.fin_limit_rad);
  out.stern_rad = std::clamp(cmd.stern_rad, -lim.fin_limit_rad, lim.fin_limit_rad);
  out.rpm_port = std::clamp(cmd.rpm_port, -lim.prop_limit_rpm, lim.prop_limit_rpm);
  out.rpm_stbd = std::clamp(cmd.rpm_stbd, -lim.prop_limit_rpm, lim.prop_limit_rpm);
  return out;
}

ActuatorState actuator_rates(const ActuatorState& state, const ActuatorCommand& saturated_cmd,
                             const ActuatorLimits& lim) {
  const double inv_tau = 1.0 / lim.time_constant_s;
  const double fin_rate = lim.fin_rate_limit_radps;
  ActuatorState rate;
  rate.rudder_rad =
      std::clamp((saturated_cmd.rudder_rad - state.rudder_rad) * inv_tau, -fin_rate, fin_rate);
  rate.stern_rad =
      std::clamp((saturated_cmd.stern_rad - state.stern_rad) * inv_tau, -fin_rate, fin_rate);
  rate.rpm_port = (saturated_cmd.rpm_port - state.rpm_port) * inv_tau;
  rate.rpm_stbd = (saturated_cmd.rpm_stbd - state.rpm_stbd) * inv_tau;
  return rate;
}

}  // namespace auv::sim
