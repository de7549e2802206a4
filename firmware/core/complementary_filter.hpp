// A complementary filter: an angle or a position from its own measurement at low
// frequencies and from the integral of its measured rate at high ones,
//
//   dx_f/dt = rate + k (x - x_f),    i.e.  x_f = k / (s + k) x + 1 / (s + k) rate,
//
// so white noise on x reaches x_f only below the crossover k [rad/s], and noise on the rate
// only integrated (and bounded by k). With exact measurements (rate = dx/dt) x_f = x but
// for the discretisation (forward Euler at the control period: an error of
// ~(d2x/dt2) dt / (2 k), millimetres here).
//
// Why the diving law has one (issue 10, part 3; docs/autopilot.md): the backstepping law
// differentiates what it is given twice (its command filters give dalpha1/dt and
// dalpha2/dt, and alpha1 holds -c1 z), so the depth noise of an INS reached the stern plane
// amplified: nav-grade depth noise (2 cm) alone, through two filtered derivatives, is a
// fraction of a radian of stern plane. Why the guidance has one: the LOS law turns the
// cross-track error into a heading command over the look-ahead (2L = 10.6 m), so a MEMS
// INS's 0.5 m of position noise was ~0.05 rad of heading command noise per tick.
#pragma once

#include "firmware/core/real.hpp"

namespace auv::core::inline AUV_CORE_VARIANT {

class ComplementaryFilter {
 public:
  /// One step of dt_s > 0 with crossover k_rps > 0: the filtered value for this tick (the
  /// first update after a reset starts at the measurement), then the state moves on.
  Real update(Real measured, Real measured_rate, Real k_rps, Real dt_s);

  /// The same filter for a rate known over the period just ended (e.g. the mean of the last
  /// and this tick's measured rates, a trapezoid: no lag on a steady turn): predict to this
  /// tick with it, then correct towards this tick's measurement; the first update after a
  /// reset starts at the measurement. Returns the filtered value for this tick.
  Real step(Real measured, Real rate_over_last_period, Real k_rps, Real dt_s);

  /// Starts again at the next measurement.
  void reset() { started_ = false; }
  /// The value held moves by `delta` (the measurement's origin moved by -delta).
  void offset(Real delta) { value_ += delta; }
  [[nodiscard]] Real value() const { return value_; }

 private:
  Real value_ = R(0);
  bool started_ = false;
};

}  // namespace auv::core::inline AUV_CORE_VARIANT
