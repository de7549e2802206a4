// First-order command filter (backward Euler).
#include "firmware/core/control/command_filter.hpp"

namespace auv::core::inline AUV_CORE_VARIANT::control {

CommandFilter::Output CommandFilter::update(Real input, Real dt_s) {
  if (!started_) {
    state_.value = input;
    state_.rate = R(0);
    started_ = true;
    return state_;
  }
  const Real tau = time_constant_s_ > R(0) ? time_constant_s_ : dt_s;
  const Real previous = state_.value;
  state_.value = (tau * previous + dt_s * input) / (tau + dt_s);
  state_.rate = (state_.value - previous) / dt_s;
  return state_;
}

}  // namespace auv::core::inline AUV_CORE_VARIANT::control
