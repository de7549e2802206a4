// Keyed normal variates.
#include "host_sim/uncertainty/keyed_random.hpp"

#include <cmath>
#include <numbers>

namespace auv::sim::rng {

double KeyedStream::normal(std::uint64_t index) const {
  const std::uint64_t h = bits(index);
  // Two independent uniforms from one index: the second word of the pair is a re-hash.
  const double u1 = 1.0 - unit_interval(h);  // (0, 1]: log stays finite
  const double u2 = unit_interval(mix64(h ^ 0xD1B54A32D192ED03ull));
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

}  // namespace auv::sim::rng
