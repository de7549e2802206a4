// The one scalar type of the controller core.
//
// Every law in firmware/core computes in `Real`. The vehicle build uses float; the
// fixed-point build (AUV_CORE_FIXED, variant.hpp) replaces this alias (and math.hpp) without
// touching the laws. Two more names serve the few quantities one 32-bit fixed-point format
// cannot hold beside the others (fixed/formats.hpp): `SmallReal` (b ~ 2e-5, k_T ~ 4e-5),
// `LargeReal` (moments and inertias up to ~1e6) and `FineReal` (adaptive parameters, whose
// increments per step are far below Real's resolution). In the float build all four are
// float, so writing a quantity's type as one of them changes nothing there.
#pragma once

#include "firmware/core/variant.hpp"

#if defined(AUV_CORE_FIXED)
#include "firmware/core/fixed/formats.hpp"
#endif

namespace auv::core::inline AUV_CORE_VARIANT {

#if defined(AUV_CORE_FIXED)

using Real = fixed::RealQ;
using SmallReal = fixed::SmallQ;
using LargeReal = fixed::LargeQ;
using FineReal = fixed::FineQ;

// Literals are converted at compile time only (consteval): no floating point at run time.
consteval Real R(double value) {
  return Real::from_double(value);
}
consteval SmallReal RS(double value) {
  return SmallReal::from_double(value);
}
consteval LargeReal RL(double value) {
  return LargeReal::from_double(value);
}
consteval FineReal RF(double value) {
  return FineReal::from_double(value);
}

#else

using Real = float;
using SmallReal = float;
using LargeReal = float;
using FineReal = float;

/// Real from a compile-time literal, written once so that a fixed-point Real can
/// intercept the conversion: `R(2.5)`.
constexpr Real R(double value) {
  return static_cast<Real>(value);
}
/// The same for a SmallReal / LargeReal / FineReal quantity (float: the same conversion as R).
constexpr SmallReal RS(double value) {
  return static_cast<SmallReal>(value);
}
constexpr LargeReal RL(double value) {
  return static_cast<LargeReal>(value);
}
constexpr FineReal RF(double value) {
  return static_cast<FineReal>(value);
}

#endif

}  // namespace auv::core::inline AUV_CORE_VARIANT
