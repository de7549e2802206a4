// Second-order heading reference model with wrap-around and optional limits.
#include "firmware/core/guidance/reference_model.hpp"

#include "firmware/core/math.hpp"

namespace auv::core::inline AUV_CORE_VARIANT::guidance {

namespace m = auv::core::math;

namespace {

/// Largest omega h per sub-step: the discrete poles of the scheme are real and positive
/// (no overshoot at zeta = 1) for omega h < 1/2; keep a margin.
constexpr Real kMaxOmegaStep = R(0.25);
constexpr int kMaxSubsteps = 16;

}  // namespace

ReferenceModelConfigError validate(const ReferenceModelConfig& config) {
  if (!(config.natural_frequency_rps > R(0)) || !m::is_finite(config.natural_frequency_rps)) {
    return ReferenceModelConfigError::kBadNaturalFrequency;
  }
  if (!(config.damping_ratio > R(0)) || !m::is_finite(config.damping_ratio)) {
    return ReferenceModelConfigError::kBadDamping;
  }
  if (!(config.max_rate_rps >= R(0)) || !m::is_finite(config.max_rate_rps)) {
    return ReferenceModelConfigError::kBadRateLimit;
  }
  if (!(config.max_accel_rps2 >= R(0)) || !m::is_finite(config.max_accel_rps2)) {
    return ReferenceModelConfigError::kBadAccelLimit;
  }
  return ReferenceModelConfigError::kOk;
}

ReferenceModelConfigError HeadingReferenceModel::configure(const ReferenceModelConfig& config) {
  const ReferenceModelConfigError error = validate(config);
  if (error == ReferenceModelConfigError::kOk) {
    config_ = config;
  }
  return error;
}

void HeadingReferenceModel::reset(Real angle_rad, Real rate_rps) {
  state_.angle_rad = m::wrap_pi(angle_rad);
  state_.rate_rps = config_.max_rate_rps > R(0)
                        ? m::clamp(rate_rps, -config_.max_rate_rps, config_.max_rate_rps)
                        : rate_rps;
  state_.accel_rps2 = R(0);
  output_ = state_;
}

ReferenceOutput HeadingReferenceModel::update(Real target_rad, Real target_rate_rps, Real dt_s,
                                              Real target_accel_rps2) {
  if (!(dt_s > R(0))) {
    return output_;
  }
  const Real omega = config_.natural_frequency_rps;
  const Real zeta = config_.damping_ratio;

  // Sub-steps keep omega h <= kMaxOmegaStep, inside the no-overshoot range of the scheme.
  int substeps = 1;
  Real substeps_real = R(1);
  while (substeps < kMaxSubsteps && omega * dt_s > kMaxOmegaStep * substeps_real) {
    ++substeps;
    substeps_real += R(1);
  }
  const Real h_s = dt_s / substeps_real;

  const Real start_rate_rps = state_.rate_rps;
  Real angle = state_.angle_rad;
  Real rate = state_.rate_rps;
  for (int k = 0; k < substeps; ++k) {
    const Real error_rad = m::wrap_pi(target_rad - angle);  // the short way round
    Real accel = target_accel_rps2 + m::square(omega) * error_rad +
                 R(2) * zeta * omega * (target_rate_rps - rate);
    if (config_.max_accel_rps2 > R(0)) {
      accel = m::clamp(accel, -config_.max_accel_rps2, config_.max_accel_rps2);
    }
    rate += accel * h_s;
    if (config_.max_rate_rps > R(0)) {
      rate = m::clamp(rate, -config_.max_rate_rps, config_.max_rate_rps);
    }
    angle = m::wrap_pi(angle + rate * h_s);
  }

  output_.angle_rad = state_.angle_rad;
  output_.rate_rps = start_rate_rps;
  output_.accel_rps2 = (rate - start_rate_rps) / dt_s;
  state_.angle_rad = angle;
  state_.rate_rps = rate;
  state_.accel_rps2 = output_.accel_rps2;
  return output_;
}

}  // namespace auv::core::inline AUV_CORE_VARIANT::guidance
