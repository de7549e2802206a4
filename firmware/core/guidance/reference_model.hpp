// Second-order heading reference model: psi_d -> psi_ref, dpsi_ref/dt, d2psi_ref/dt2.
//
//   d2psi_ref/dt2 = a_ff + omega^2 wrap(psi_d - psi_ref) + 2 zeta omega (r_ff - dpsi_ref/dt)
//
// critically damped by default (zeta = 1). The error is wrapped, so the reference always
// turns the short way round across +-pi, and psi_ref itself is kept in (-pi, pi].
// r_ff is an optional rate feedforward of psi_d (the guidance passes the turn rate of the
// path tangent): with r_ff = 0 this is the textbook model, which lags a ramp such as a
// circle's tangent by 2 zeta r / omega; with the feedforward a steady turn is followed
// without lag. With the rate alone, a turn whose rate changes is followed with the lag
// (d r_ff/dt) / omega^2; a_ff, the feedforward of that change, removes it. Optional limits
// clamp the acceleration and then the rate.
//
// Timing: update(target at t_k) returns the reference at t_k (angle and rate of the state,
// and the acceleration the model has with this target), then advances the state to
// t_k + dt. So the first output after reset is the reset angle and rate, the reference
// never jumps, and a ramp with its feedforward is followed with zero error at the samples.
// Discretisation: semi-implicit Euler, r <- sat(r + a h), psi <- psi + r h, in sub-steps h
// with omega h <= 1/4 (at zeta = 1 the discrete poles are real and positive for omega h <
// 1/2: a step settles without overshoot). The reported acceleration is the effective one
// over the coming step, (r(k+1) - r(k)) / dt (limits included), so with a single sub-step
// psi(k) - psi(k-1) = r(k) dt and r(k+1) - r(k) = a(k) dt exactly.
#pragma once

#include <cstdint>

#include "firmware/core/real.hpp"

namespace auv::core::inline AUV_CORE_VARIANT::guidance {

struct ReferenceModelConfig {
  Real natural_frequency_rps = R(0.5);  ///< omega > 0 [rad/s]
  Real damping_ratio = R(1);            ///< zeta > 0, 1 = critically damped
  Real max_rate_rps = R(0);             ///< |dpsi_ref/dt| bound [rad/s], 0 = none
  Real max_accel_rps2 = R(0);           ///< |d2psi_ref/dt2| bound [rad/s^2], 0 = none
};

enum class ReferenceModelConfigError : std::uint8_t {
  kOk = 0,
  kBadNaturalFrequency,  ///< omega not > 0
  kBadDamping,           ///< zeta not > 0
  kBadRateLimit,         ///< negative or not finite
  kBadAccelLimit,        ///< negative or not finite
};

[[nodiscard]] ReferenceModelConfigError validate(const ReferenceModelConfig& config);

struct ReferenceOutput {
  Real angle_rad = R(0);   ///< psi_ref in (-pi, pi]
  Real rate_rps = R(0);    ///< dpsi_ref/dt
  Real accel_rps2 = R(0);  ///< d2psi_ref/dt2
};

class HeadingReferenceModel {
 public:
  /// Applies a configuration that `validate` accepts (else keeps the previous one);
  /// the state is kept.
  [[nodiscard]] ReferenceModelConfigError configure(const ReferenceModelConfig& config);

  /// Starts the model at `angle_rad` turning at `rate_rps` (e.g. the measured heading).
  void reset(Real angle_rad, Real rate_rps);

  /// Reference now for `target_rad` with feedforward rate `target_rate_rps` and
  /// acceleration `target_accel_rps2`, then advances the state by dt_s > 0. For dt_s <= 0
  /// the previous output is returned, nothing moves.
  ReferenceOutput update(Real target_rad, Real target_rate_rps, Real dt_s,
                         Real target_accel_rps2 = R(0));

  /// The state (angle, rate) at the next sample; accel_rps2 is the last applied one.
  [[nodiscard]] const ReferenceOutput& state() const { return state_; }
  /// The last value returned by update.
  [[nodiscard]] const ReferenceOutput& output() const { return output_; }
  [[nodiscard]] const ReferenceModelConfig& config() const { return config_; }

 private:
  ReferenceModelConfig config_{};
  ReferenceOutput state_{};
  ReferenceOutput output_{};
};

}  // namespace auv::core::inline AUV_CORE_VARIANT::guidance
