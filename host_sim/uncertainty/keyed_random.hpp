// The bench's own random numbers: counter-based, so a value is a pure function of its key.
//
// Why not <random>: the standard library's distributions (normal, uniform_real) are not
// specified bit for bit and differ between library versions, and a stream's values depend on
// how many were drawn before. Here every value is keyed, e.g. (campaign seed, draw index,
// channel, tick): both autopilots of a pair see the same noise whatever else was drawn, and
// a draw is the same on every machine. The mixer is SplitMix64's finaliser (Steele, Lea and
// Flood 2014), applied once per key word; uniforms take the top 53 bits; normals are the
// Box-Muller transform of two keyed uniforms.
#pragma once

#include <cstdint>
#include <initializer_list>

namespace auv::sim::rng {

/// SplitMix64's finaliser: a bijection of 64-bit words with good avalanche.
[[nodiscard]] constexpr std::uint64_t mix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

/// One 64-bit word for a key of several words (order matters).
[[nodiscard]] constexpr std::uint64_t hash_key(std::initializer_list<std::uint64_t> words) {
  std::uint64_t h = 0x6A09E667F3BCC909ull;  // any fixed start; sqrt(2)'s fraction bits
  for (const std::uint64_t w : words) {
    h = mix64(h ^ mix64(w));
  }
  return h;
}

/// Uniform in [0, 1) from a hashed key: the top 53 bits, exactly representable.
[[nodiscard]] constexpr double unit_interval(std::uint64_t h) {
  return static_cast<double>(h >> 11) * 0x1.0p-53;
}

/// A stream of keyed values under one prefix (seed, draw, ...): value i of channel c is
/// hash(prefix, c, i). Copyable, no state beyond the prefix.
class KeyedStream {
 public:
  constexpr explicit KeyedStream(std::uint64_t prefix) : prefix_(prefix) {}
  constexpr KeyedStream(std::initializer_list<std::uint64_t> key) : prefix_(hash_key(key)) {}

  /// A sub-stream: for a named quantity or a channel.
  [[nodiscard]] constexpr KeyedStream sub(std::uint64_t word) const {
    return KeyedStream(hash_key({prefix_, word}));
  }

  [[nodiscard]] constexpr std::uint64_t bits(std::uint64_t index) const {
    return hash_key({prefix_, index});
  }

  /// Uniform in [0, 1).
  [[nodiscard]] constexpr double uniform(std::uint64_t index) const {
    return unit_interval(bits(index));
  }

  /// Uniform in [lo, hi] (lo when lo == hi).
  [[nodiscard]] constexpr double uniform(std::uint64_t index, double lo, double hi) const {
    return lo + (hi - lo) * uniform(index);
  }

  /// Standard normal (Box-Muller on two keyed uniforms; the first is kept off 0).
  [[nodiscard]] double normal(std::uint64_t index) const;

 private:
  std::uint64_t prefix_;
};

/// A fixed 64-bit code for a short name ("rudder", "nav.north"): FNV-1a, so that keys read
/// as names in the code and stay the same when channels are added or reordered.
[[nodiscard]] constexpr std::uint64_t name_code(const char* name) {
  std::uint64_t h = 0xCBF29CE484222325ull;
  for (const char* c = name; *c != '\0'; ++c) {
    h = (h ^ static_cast<unsigned char>(*c)) * 0x100000001B3ull;
  }
  return h;
}

}  // namespace auv::sim::rng
