// The one scalar type of the controller core.
//
// Every law in firmware/core computes in `Real`. The vehicle build uses float; a
// fixed-point build replaces this alias (and math.hpp) without touching the laws.
#pragma once

namespace auv::core {

using Real = float;

/// Real from a compile-time literal, written once so that a fixed-point Real can
/// intercept the conversion: `R(2.5)`.
constexpr Real R(double value) {
  return static_cast<Real>(value);
}

}  // namespace auv::core
