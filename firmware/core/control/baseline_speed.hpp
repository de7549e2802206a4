// Baseline speed autopilot: PI speed -> total surge thrust with conditional-integration
// anti-windup (the conventional design the adaptive speed law is compared against).
//
//   X_prop = clamp( kp (u_d - u) + I, thrust_min, thrust_max ),  dI/dt = ki (u_d - u)
#pragma once

#include "firmware/core/control/control_status.hpp"
#include "firmware/core/control/pid.hpp"
#include "firmware/core/real.hpp"

namespace auv::core::inline AUV_CORE_VARIANT::control {

struct BaselineSpeedConfig {
  PidConfig pid{};  ///< on u_d - u [m/s] -> thrust [N]; limits = thrust limits; kd unused

  /// NPS AUV II at 1.8 m/s: m_u du/dt = -2 |X_uu| u0 du + X on the linearised model
  /// (m_u = 6023 kg, slope 199.6 N/(m/s)): omega = 0.3 rad/s, zeta = 0.85; thrust +-525 N.
  static BaselineSpeedConfig nps_auv2();
};

class BaselineSpeed {
 public:
  using Config = BaselineSpeedConfig;

  struct Inputs {
    Real surge_mps = R(0);
    Real surge_ref_mps = R(0);
  };

  struct Output {
    Real thrust_n = R(0);
    bool saturated = false;
    ControlStatus status = ControlStatus::kNotConfigured;
  };

  struct State {
    Real error_mps = R(0);  ///< u - u_d (the project's sign convention)
    Pid::State pid{};
  };

  BaselineSpeed() = default;
  explicit BaselineSpeed(const Config& config) { (void)configure(config); }

  ConfigError configure(const Config& config);
  [[nodiscard]] Output update(const Inputs& in, Real dt_s);
  void reset();

  [[nodiscard]] bool configured() const { return configured_; }
  [[nodiscard]] const State& state() const { return state_; }
  [[nodiscard]] const Config& config() const { return config_; }

 private:
  Config config_{};
  Pid pid_{};
  State state_{};
  Output last_{};
  bool configured_ = false;
};

}  // namespace auv::core::inline AUV_CORE_VARIANT::control
