// First-order command filter of dynamic surface control (PAPER_NOTES section 3):
//
//   tau d(alpha_f)/dt + alpha_f = alpha,   d(alpha)/dt ~ d(alpha_f)/dt = (alpha - alpha_f) / tau
//
// so a backstepping law gets the derivative of its virtual control without differentiating
// the network. Discretised by backward Euler, stable for every tau > 0 and dt > 0:
//   alpha_f(k+1) = (tau alpha_f(k) + dt alpha(k+1)) / (tau + dt),
//   rate(k+1)    = (alpha_f(k+1) - alpha_f(k)) / dt = (alpha(k+1) - alpha_f(k+1)) / tau,
// so value and rate are consistent. The first sample after construction or reset starts the
// filter on its input (rate 0), so a controller that wakes up does not see a derivative kick.
#pragma once

#include "firmware/core/real.hpp"

namespace auv::core::inline AUV_CORE_VARIANT::control {

class CommandFilter {
 public:
  struct Output {
    Real value = R(0);  ///< alpha_f
    Real rate = R(0);   ///< d(alpha_f)/dt [unit of alpha per s]
  };

  static constexpr Real kDefaultTimeConstantS = R(0.2);

  /// tau [s]: values <= 0 are taken as tau = dt (the fastest filter of the period). (The
  /// default through a constant: clang 14 refuses a consteval call in a default argument.)
  explicit CommandFilter(Real time_constant_s = kDefaultTimeConstantS)
      : time_constant_s_(time_constant_s) {}

  void set_time_constant(Real time_constant_s) { time_constant_s_ = time_constant_s; }

  /// One step of dt_s > 0 (the caller checks dt).
  Output update(Real input, Real dt_s);

  /// Forget the state: the next update starts on its input.
  void reset() {
    state_ = Output{};
    started_ = false;
  }

  [[nodiscard]] const Output& state() const { return state_; }
  [[nodiscard]] bool started() const { return started_; }

 private:
  Real time_constant_s_;
  Output state_{};
  bool started_ = false;
};

}  // namespace auv::core::inline AUV_CORE_VARIANT::control
