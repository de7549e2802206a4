// Nominal NPS AUV II coefficients the controllers are designed with (the designer's
// knowledge of the plant, not the plant): dimensional values computed from the published
// non-dimensional derivatives (Healey & Lienard 1993, shared/vehicles/nps_auv2.md).
//
// Prime coefficients are scaled by 1/2 rho L^k (forces: L^2 u^2 for drag, L^3 for added
// mass and fin forces per u^2 ...), as in Fossen's handbook. Inertias and the pitch damping
// are LargeReal and the thrust coefficient SmallReal (real.hpp): in the fixed-point build
// they are beyond Real's range or below its resolution; in float all are float.
#pragma once

#include "firmware/core/real.hpp"

namespace auv::core::inline AUV_CORE_VARIANT::control {

struct NpsAuv2Nominal {
  Real design_speed_mps;  ///< the paper's desired surge speed, 1.8 m/s

  // Surge (Sec. 3.1).
  Real surge_mass_kg;                       ///< m_u = m - X_udot ~ 6023 kg
  Real surge_drag_n_per_mps2;               ///< X_u|u| = -1/2 rho L^2 Cd0 ~ -55.43 N/(m/s)^2 (< 0)
  SmallReal thrust_coeff_total_n_per_rpm2;  ///< both propellers: T = k n|n|, ~8.753e-5 N/rpm^2
  Real fin_drag_n_per_mps2_rad2;  ///< X_drdr = X_dsds = 1/2 rho L^2 X'_dd ~ -143.96 (< 0): the
                                  ///< drag of a turned fin, X = X_dd u|u| delta^2

  // Pitch (Sec. 3.2).
  LargeReal pitch_inertia_kgm2;         ///< I_y - M_qdot ~ 50022 kg m^2 (b = 1 / this)
  LargeReal pitch_damping_nms_per_mps;  ///< M_uq = 1/2 rho L^4 M'_uq: M = M_uq u q, < 0
  Real stern_moment_nm_per_rad_mps2;    ///< M_ds = 1/2 rho L^3 M'_ds ~ -3128 (< 0: +delta_s pitches
                                        ///< nose down)
  Real restoring_moment_nm;             ///< z_G W: M = -z_G W sin(theta) ~ 3257 N m

  // Yaw (Sec. 3.3.2).
  LargeReal yaw_inertia_kgm2;          ///< I_z - N_rdot ~ 20874 kg m^2
  Real yaw_damping_nms_per_mps;        ///< N_ur = 1/2 rho L^4 N'_r: N = N_ur u r, < 0
  Real rudder_moment_nm_per_rad_mps2;  ///< N_dr = 1/2 rho L^3 N'_dr ~ -991.9 (< 0: +delta_r turns
                                       ///< to port)
};

/// The nominal data, computed from the prime coefficients.
[[nodiscard]] NpsAuv2Nominal nps_auv2_nominal();

}  // namespace auv::core::inline AUV_CORE_VARIANT::control
