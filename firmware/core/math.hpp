// The maths facade of the controller core: every transcendental and helper the laws
// use goes through here, so that a fixed-point build can provide its own versions.
//
// Both builds give the same set (math_float.hpp, fixed/math_fixed.hpp):
//   kPi, kTwoPi; sin, cos, atan, atan2, sqrt, exp, hypot, abs, is_finite; min, max, clamp,
//   square, sign, wrap_pi, safe_div; mul<To>(a, b), div<To>(a, b): a product / quotient whose
//   result is a SmallReal or LargeReal quantity (in float plainly a * b, a / b).
#pragma once

#include "firmware/core/real.hpp"

#if defined(AUV_CORE_FIXED)
#include "firmware/core/fixed/math_fixed.hpp"
#else
#include "firmware/core/math_float.hpp"
#endif
