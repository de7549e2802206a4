// The way home after an abort: to the surface, since a neutrally buoyant vehicle whose
// propellers stop stays at its depth.
//
// With navigation, a controlled ascent: both propellers at a set rpm, the stern plane
// holding a nose-up pitch (a PD law on pitch and pitch rate), the rudder holding the heading
// the vehicle had when the ascent began (a PD law on heading and yaw rate); near the
// surface the propellers stop and the fins centre, and the vehicle's own buoyancy (if any)
// does the rest. Without navigation, an open-loop ascent: a fixed rpm and the stern plane
// nose up for a set time, then everything off.
//
// Signs (NPS AUV II, actuator_command.hpp): positive rudder turns to port (yaw decreases),
// positive stern plane pitches the nose down; pitch is positive nose up.
#pragma once

#include "firmware/core/autopilot/actuator_command.hpp"
#include "firmware/core/autopilot/ascent_setup.hpp"
#include "firmware/core/real.hpp"

namespace auv::core::inline AUV_CORE_VARIANT {

namespace ascent_detail {
/// A default of AscentSetup's as this build's Real, at compile time.
#if defined(AUV_CORE_FIXED)
consteval Real from_setup(float x) {
  return Real::from_double(static_cast<double>(x));
}
#else
constexpr Real from_setup(float x) {
  return x;
}
#endif
}  // namespace ascent_detail

/// The defaults are AscentSetup's (ascent_setup.hpp), the one place of the numbers.
struct AscentConfig {
  /// Both propellers while climbing (~1.6 m/s: a heavy vehicle needs lift).
  Real rpm = ascent_detail::from_setup(AscentSetup{}.rpm);
  /// Nose-up pitch held (20 deg).
  Real pitch_rad = ascent_detail::from_setup(AscentSetup{}.pitch_rad);
  /// Stern rad per rad of pitch error, and per rad/s of pitch rate (damping).
  Real pitch_gain = ascent_detail::from_setup(AscentSetup{}.pitch_gain);
  Real pitch_rate_gain = ascent_detail::from_setup(AscentSetup{}.pitch_rate_gain);
  /// Rudder rad per rad of heading error, and per rad/s of yaw rate.
  Real heading_gain = ascent_detail::from_setup(AscentSetup{}.heading_gain);
  Real yaw_rate_gain = ascent_detail::from_setup(AscentSetup{}.yaw_rate_gain);
  /// 20 deg, the fins' travel.
  Real fin_limit_rad = ascent_detail::from_setup(AscentSetup{}.fin_limit_rad);
  /// Shallower: propellers off, fins centred.
  Real surface_depth_m = ascent_detail::from_setup(AscentSetup{}.surface_depth_m);
  /// Without navigation: this rpm, the stern plane nose up (5 deg), for this long; then
  /// everything off.
  Real open_loop_rpm = ascent_detail::from_setup(AscentSetup{}.open_loop_rpm);
  Real open_loop_stern_rad = ascent_detail::from_setup(AscentSetup{}.open_loop_stern_rad);
  Real open_loop_time_s = ascent_detail::from_setup(AscentSetup{}.open_loop_time_s);
};

/// Empty when the configuration is usable, else what is wrong (a static string).
[[nodiscard]] const char* validate(const AscentConfig& config);

/// The configuration of a setup, in this build's Real (the fixed build reads the floats by
/// their bits: integer code only).
[[nodiscard]] AscentConfig ascent_config(const AscentSetup& setup);

/// What the ascent law reads of a navigation reading.
struct AscentInputs {
  Real depth_m = R(0);
  Real pitch_rad = R(0);
  Real yaw_rad = R(0);
  Real pitch_rate_rps = R(0);
  Real yaw_rate_rps = R(0);
};

class Ascent {
 public:
  explicit Ascent(const AscentConfig& config = {}) : config_(config) {}

  void configure(const AscentConfig& config) { config_ = config; }
  [[nodiscard]] const AscentConfig& config() const { return config_; }

  /// A new ascent: the heading to hold is that of the first reading, the open-loop timer
  /// starts at the first tick without one.
  void reset();

  /// One tick with a reading: the controlled ascent.
  [[nodiscard]] ActuatorCommand with_navigation(const AscentInputs& in);

  /// One tick without a reading, dt_s after the last: the open-loop ascent.
  [[nodiscard]] ActuatorCommand without_navigation(Real dt_s);

  /// The vehicle came within the surface depth (and the propellers are off).
  [[nodiscard]] bool at_surface() const { return at_surface_; }
  /// The open-loop timer ran out (everything is off).
  [[nodiscard]] bool timer_expired() const {
    return open_loop_elapsed_s_ > config_.open_loop_time_s;
  }

 private:
  AscentConfig config_;
  bool heading_held_ = false;
  Real heading_rad_ = R(0);
  Real open_loop_elapsed_s_ = R(0);
  bool at_surface_ = false;
};

}  // namespace auv::core::inline AUV_CORE_VARIANT
