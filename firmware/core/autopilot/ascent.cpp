// The ascent laws (ascent.hpp): two PD loops and a timer.
#include "firmware/core/autopilot/ascent.hpp"

#include "firmware/core/math.hpp"
#if defined(AUV_CORE_FIXED)
#include "firmware/core/fixed/q_convert.hpp"
#endif

namespace auv::core::inline AUV_CORE_VARIANT {

namespace {

#if !defined(AUV_CORE_FIXED)
// The defaults were the literals R(1500), R(0.35), ...: AscentSetup's floats are the same.
static_assert(AscentConfig{}.pitch_rad == static_cast<float>(0.35) &&
              AscentConfig{}.fin_limit_rad == static_cast<float>(0.349) &&
              AscentConfig{}.open_loop_stern_rad == static_cast<float>(0.0873) &&
              AscentConfig{}.rpm == 1500.0f && AscentConfig{}.open_loop_time_s == 180.0f);
#endif

Real real_of(float x) {
#if defined(AUV_CORE_FIXED)
  return fixed::from_float<Real>(x);
#else
  return x;
#endif
}

}  // namespace

AscentConfig ascent_config(const AscentSetup& s) {
  AscentConfig c;
  c.rpm = real_of(s.rpm);
  c.pitch_rad = real_of(s.pitch_rad);
  c.pitch_gain = real_of(s.pitch_gain);
  c.pitch_rate_gain = real_of(s.pitch_rate_gain);
  c.heading_gain = real_of(s.heading_gain);
  c.yaw_rate_gain = real_of(s.yaw_rate_gain);
  c.fin_limit_rad = real_of(s.fin_limit_rad);
  c.surface_depth_m = real_of(s.surface_depth_m);
  c.open_loop_rpm = real_of(s.open_loop_rpm);
  c.open_loop_stern_rad = real_of(s.open_loop_stern_rad);
  c.open_loop_time_s = real_of(s.open_loop_time_s);
  return c;
}

const char* validate(const AscentConfig& c) {
  const Real non_negative[] = {c.rpm,           c.pitch_gain,       c.pitch_rate_gain,
                               c.heading_gain,  c.yaw_rate_gain,    c.surface_depth_m,
                               c.open_loop_rpm, c.open_loop_time_s, c.open_loop_stern_rad};
  for (const Real x : non_negative) {
    if (!(x >= R(0))) {
      return "an ascent gain, rpm, depth or time is negative";
    }
  }
  if (!(c.fin_limit_rad > R(0))) {
    return "the ascent's fin limit must be above 0";
  }
  if (!(c.pitch_rad > R(0)) || c.pitch_rad > c.fin_limit_rad * R(2)) {
    return "the ascent pitch must be nose up (> 0) and moderate";
  }
  if (c.open_loop_stern_rad > c.fin_limit_rad) {
    return "the open-loop stern plane is beyond the fin limit";
  }
  return "";
}

void Ascent::reset() {
  heading_held_ = false;
  open_loop_elapsed_s_ = R(0);
  at_surface_ = false;
}

ActuatorCommand Ascent::with_navigation(const AscentInputs& in) {
  if (!heading_held_) {
    heading_held_ = true;
    heading_rad_ = in.yaw_rad;
  }
  at_surface_ = at_surface_ || in.depth_m < config_.surface_depth_m;
  if (at_surface_) {
    return ActuatorCommand{};  // propellers off, fins centred
  }
  const Real limit = config_.fin_limit_rad;
  // Nose-up pitch error > 0 needs a nose-up moment: a negative stern plane.
  const Real pitch_error = config_.pitch_rad - in.pitch_rad;
  const Real stern =
      math::clamp(-config_.pitch_gain * pitch_error + config_.pitch_rate_gain * in.pitch_rate_rps,
                  -limit, limit);
  // A heading error > 0 (turn to starboard) needs a negative rudder.
  const Real heading_error = math::wrap_pi(heading_rad_ - in.yaw_rad);
  const Real rudder =
      math::clamp(-config_.heading_gain * heading_error + config_.yaw_rate_gain * in.yaw_rate_rps,
                  -limit, limit);
  return ActuatorCommand{config_.rpm, config_.rpm, rudder, stern};
}

ActuatorCommand Ascent::without_navigation(Real dt_s) {
  open_loop_elapsed_s_ = open_loop_elapsed_s_ + dt_s;
  if (at_surface_ || open_loop_elapsed_s_ > config_.open_loop_time_s) {
    return ActuatorCommand{};
  }
  return ActuatorCommand{config_.open_loop_rpm, config_.open_loop_rpm, R(0),
                         -config_.open_loop_stern_rad};
}

}  // namespace auv::core::inline AUV_CORE_VARIANT
