// The gain 1 - exp(-dt / tau) of a first-order low-pass discretised exactly for a held
// input, kept for the last (tau, dt): the node steps at one period, so the exp is taken
// once, not every tick (two of them were ~100 instructions of the step).
#pragma once

#include "firmware/core/math.hpp"
#include "firmware/core/real.hpp"

namespace auv::core::inline AUV_CORE_VARIANT {

class LowPassGain {
 public:
  /// 1 - exp(-dt_s / tau_s); 1 (no filter) unless tau_s > 0 and dt_s > 0.
  Real operator()(Real tau_s, Real dt_s) {
    if (!(valid_ && tau_s == tau_s_ && dt_s == dt_s_)) {
      tau_s_ = tau_s;
      dt_s_ = dt_s;
      gain_ = (tau_s > R(0) && dt_s > R(0)) ? R(1) - math::exp(-dt_s / tau_s) : R(1);
      valid_ = true;
    }
    return gain_;
  }

 private:
  Real tau_s_ = R(0);
  Real dt_s_ = R(0);
  Real gain_ = R(1);
  bool valid_ = false;
};

}  // namespace auv::core::inline AUV_CORE_VARIANT
