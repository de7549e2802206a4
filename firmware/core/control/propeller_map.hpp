// Propeller map: total surge thrust <-> speed of each propeller.
//
// Each of the `count` identical propellers gives T_i = k_T n|n| (n [rpm], k_T [N/rpm^2]);
// the commanded total thrust is split equally, so T = count k_T n|n| and
// n = sign(T) sqrt(|T| / (count k_T)), clamped to +-rpm_max. The map is symmetric
// (reverse thrust as in Healey's model, where the thrust term is |n| n).
//
// NPS AUV II (Healey): T_total = 1/2 rho L^2 Cd0 (0.012 n_rad)^2, n_rad = n_rpm 2 pi / 60,
// i.e. 8.753e-5 N/rpm^2 for the pair, 4.376e-5 per propeller: 1432.4 rpm gives 179.6 N,
// the drag at 1.8 m/s.
//
// k_T (~4e-5) is a SmallReal and n^2 (up to 6e6) a LargeReal (real.hpp): in the fixed-point
// build neither fits Real, so T / (count k_T) is formed as a LargeReal before its square
// root and k_T n |n| as (k_T n) |n|, whose first factor is a SmallReal below 0.5.
#pragma once

#include <cstdint>

#include "firmware/core/control/control_status.hpp"
#include "firmware/core/real.hpp"

namespace auv::core::inline AUV_CORE_VARIANT::control {

struct PropellerMapConfig {
  SmallReal thrust_coeff_n_per_rpm2 = RS(0);  ///< k_T of ONE propeller [N/rpm^2], > 0
  Real rpm_max = R(0);                        ///< |n| limit of each propeller [rpm], > 0
  std::uint8_t count = 2;                     ///< identical propellers sharing the thrust, >= 1

  /// NPS AUV II hydrodynamics, two propellers, the project's raised limit of 2450 rpm
  /// (top speed ~3.08 m/s, the paper's figure; 525.4 N total).
  static PropellerMapConfig nps_auv2();
  /// The same with the published 1500 rpm limit (196.9 N, top speed 1.885 m/s).
  static PropellerMapConfig nps_auv2_stock();
};

class PropellerMap {
 public:
  PropellerMap() = default;

  /// Applies a valid configuration (else keeps the previous one).
  ConfigError configure(const PropellerMapConfig& config);

  /// Speed [rpm] of each propeller for a total thrust [N], clamped to +-rpm_max.
  [[nodiscard]] Real rpm_for_total_thrust(Real thrust_total_n) const;
  /// Total thrust [N] of all propellers turning at `rpm` each (clamped to +-rpm_max).
  [[nodiscard]] Real total_thrust_for_rpm(Real rpm) const;
  /// Largest total thrust [N] (every propeller at rpm_max).
  [[nodiscard]] Real max_total_thrust_n() const;

  [[nodiscard]] const PropellerMapConfig& config() const { return config_; }

 private:
  PropellerMapConfig config_{};
  SmallReal total_coeff_ = RS(0);  ///< count k_T
};

}  // namespace auv::core::inline AUV_CORE_VARIANT::control
