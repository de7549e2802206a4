// Amplitude and slew-rate limits on the actuator commands, applied after the laws so
// that what is sent is what the servos and motor drives can follow.
#pragma once

#include "firmware/core/autopilot/actuator_command.hpp"
#include "firmware/core/real.hpp"

namespace auv::core::inline AUV_CORE_VARIANT {

struct CommandLimits {
  Real fin_limit_rad = R(0.3490658503988659);       ///< 20 deg
  Real fin_rate_limit_rps = R(0.5235987755982988);  ///< 30 deg/s, the fin servos' slew
  Real rpm_limit = R(2450);
  Real rpm_rate_limit_per_s = R(2000);  ///< motor drive ramp [rpm/s]
};

struct ShapedCommand {
  ActuatorCommand command;
  bool rudder_limited = false;  ///< at the amplitude limit or slewing at the rate limit
  bool stern_limited = false;
  bool rpm_limited = false;
};

class CommandShaper {
 public:
  void configure(const CommandLimits& limits) { limits_ = limits; }
  /// Starts the slew limits from `current` (e.g. the failsafe command).
  void reset(const ActuatorCommand& current) { last_ = current; }
  /// One tick of dt_s [s].
  [[nodiscard]] ShapedCommand shape(const ActuatorCommand& wanted, Real dt_s);
  [[nodiscard]] const CommandLimits& limits() const { return limits_; }

 private:
  CommandLimits limits_{};
  ActuatorCommand last_{};
};

}  // namespace auv::core::inline AUV_CORE_VARIANT
