// Complementary filter.
#include "firmware/core/complementary_filter.hpp"

namespace auv::core::inline AUV_CORE_VARIANT {

Real ComplementaryFilter::update(Real measured, Real measured_rate, Real k_rps, Real dt_s) {
  if (!started_) {
    value_ = measured;
    started_ = true;
  } else {
    // Correct towards this tick's measurement, having predicted with the last rate.
    value_ += dt_s * k_rps * (measured - value_);
  }
  const Real out = value_;
  value_ += dt_s * measured_rate;  // predict to the next tick
  return out;
}

Real ComplementaryFilter::step(Real measured, Real rate_over_last_period, Real k_rps, Real dt_s) {
  if (started_) {
    value_ += dt_s * rate_over_last_period;
    value_ += dt_s * k_rps * (measured - value_);
  } else {
    value_ = measured;
    started_ = true;
  }
  return value_;
}

}  // namespace auv::core::inline AUV_CORE_VARIANT
