// The three Q formats of the fixed-point core build and what each holds (docs/fixed-point.md).
//
//   Real       Q15.16  +-32768, LSB 1.5e-5: states, errors, gains, angles, rpm, thrust
//   SmallReal   +-0.5,   LSB 2.3e-10: plant coefficients far below one LSB of Real
//              (b = 1/(I_y - M_qdot) ~ 2e-5, k_T ~ 4e-5 N/rpm^2, Cd0, prime derivatives)
//   LargeReal  Q23.8   +-8.4e6, LSB 3.9e-3: moments and inertias (M_Ty, M_ds u^2, I_y,
//              1/2 rho L^5), rpm^2
//   FineReal   Q5.26   +-32,    LSB 1.5e-8: adaptive parameters and their increments (RBF
//              weights, b_hat): gamma Phi e dt is ~1e-6 per step near convergence, below
//              one LSB of Real, and would be rounded away (adaptation stops)
// The float build makes all three `float`, so the same source is the float law unchanged.
#pragma once

#include "firmware/core/fixed/q_format.hpp"

namespace auv::core::fixed {

#ifndef AUV_FIXED_REAL_FRACTION_BITS
#define AUV_FIXED_REAL_FRACTION_BITS 16
#endif

inline constexpr int kRealFractionBits = AUV_FIXED_REAL_FRACTION_BITS;
inline constexpr int kSmallFractionBits = 32;
inline constexpr int kLargeFractionBits = 8;
inline constexpr int kFineFractionBits = 26;

using RealQ = Q<kRealFractionBits>;
using SmallQ = Q<kSmallFractionBits>;
using LargeQ = Q<kLargeFractionBits>;
using FineQ = Q<kFineFractionBits>;

}  // namespace auv::core::fixed
