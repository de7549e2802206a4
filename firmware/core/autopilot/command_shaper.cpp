// Amplitude, then slew-rate limiting of each actuator command.
#include "firmware/core/autopilot/command_shaper.hpp"

#include "firmware/core/math.hpp"

namespace auv::core::inline AUV_CORE_VARIANT {
namespace {

struct Limited {
  Real value;
  bool limited;
};

Limited limit(Real wanted, Real previous, Real amplitude, Real max_step) {
  const Real clamped = math::clamp(wanted, -amplitude, amplitude);
  const Real stepped = math::clamp(clamped, previous - max_step, previous + max_step);
  return {stepped, stepped != wanted};
}

}  // namespace

ShapedCommand CommandShaper::shape(const ActuatorCommand& wanted, Real dt_s) {
  const Real fin_step = limits_.fin_rate_limit_rps * dt_s;
  const Real rpm_step = limits_.rpm_rate_limit_per_s * dt_s;
  const Limited rudder =
      limit(wanted.rudder_rad, last_.rudder_rad, limits_.fin_limit_rad, fin_step);
  const Limited stern = limit(wanted.stern_rad, last_.stern_rad, limits_.fin_limit_rad, fin_step);
  const Limited port = limit(wanted.rpm_port, last_.rpm_port, limits_.rpm_limit, rpm_step);
  const Limited stbd = limit(wanted.rpm_stbd, last_.rpm_stbd, limits_.rpm_limit, rpm_step);
  ShapedCommand out;
  out.command = {port.value, stbd.value, rudder.value, stern.value};
  out.rudder_limited = rudder.limited;
  out.stern_limited = stern.limited;
  out.rpm_limited = port.limited || stbd.limited;
  last_ = out.command;
  return out;
}

}  // namespace auv::core::inline AUV_CORE_VARIANT
