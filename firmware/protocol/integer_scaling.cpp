// Float <-> raw steps in integers.
#include "firmware/protocol/integer_scaling.hpp"

#include <bit>

#include "firmware/contract/contract.hpp"

namespace auv::protocol {
namespace {

/// n / d and its remainder by 32-bit divisions of one byte each (the remainder stays below
/// d < 2^24, so remainder * 256 + a byte fits 32 bits): a 64-bit division would call
/// libgcc's __udivmoddi4, which the image check refuses for its unwinding table.
std::uint64_t divide(std::uint64_t n, std::uint32_t d, std::uint32_t& remainder) {
  std::uint64_t quotient = 0;
  std::uint32_t rest = 0;
  for (int byte = 7; byte >= 0; --byte) {
    const std::uint32_t digit = (rest << 8) | static_cast<std::uint32_t>((n >> (8 * byte)) & 0xFFu);
    quotient = (quotient << 8) | (digit / d);
    rest = digit % d;
  }
  remainder = rest;
  return quotient;
}

}  // namespace

std::int64_t scaled_steps(float x, std::int64_t n, std::int64_t offset_steps) {
  const bool n_valid = n > 0 && n < (std::int64_t{1} << 24);
  AUV_EXPECTS(n_valid);
  AUV_EXPECTS(offset_steps > -(std::int64_t{1} << 40) && offset_steps < (std::int64_t{1} << 40));
  // |x| < 2^(60 - bit_width(n)) keeps |x * n| below 2^60 (and excludes NaN and infinities).
  const auto n_width =
      n_valid ? static_cast<std::uint32_t>(std::bit_width(static_cast<std::uint64_t>(n))) : 24u;
  AUV_EXPECTS((std::bit_cast<std::uint32_t>(x) & 0x7FFFFFFFu) < ((127u + 60u - n_width) << 23));
  const std::uint32_t bits = std::bit_cast<std::uint32_t>(x);
  const bool negative = (bits >> 31) != 0;
  const auto biased = static_cast<std::int32_t>((bits >> 23) & 0xFFu);
  const std::uint32_t fraction = bits & 0x7FFFFFu;
  // |x| = mantissa * 2^shift (a subnormal has no hidden bit and the smallest exponent).
  const std::uint64_t mantissa = biased == 0 ? fraction : (fraction | 0x800000u);
  const std::int32_t shift = (biased == 0 ? 1 : biased) - 150;
  const std::uint64_t product = mantissa * static_cast<std::uint64_t>(n);  // < 2^48
  // |x| * n = whole + r with r in [0, 1): at_half says r >= 1/2, above_half r > 1/2.
  std::uint64_t whole = 0;
  bool at_half = false;
  bool above_half = false;
  if (shift >= 0) {
    // The contract keeps whole below 2^60; beyond it the shift is held there, so a broken
    // contract gives a wrong step, not an undefined shift (product < 2^48: room >= 12).
    const auto room = static_cast<std::int32_t>(60u - std::bit_width(product));
    whole = product << static_cast<std::uint32_t>(shift < room ? shift : room);
  } else if (shift > -63) {
    const auto drop = static_cast<std::uint32_t>(-shift);
    whole = product >> drop;
    const std::uint64_t rest = product & ((std::uint64_t{1} << drop) - 1u);
    const std::uint64_t half = std::uint64_t{1} << (drop - 1u);
    at_half = rest >= half;
    above_half = rest > half;
  }  // else |x| * n < 2^-14: whole 0, r below a half
  // In the frame of x's sign, s * (x * n - offset) = w + r with w whole; round that half
  // away from zero (r adds a step from w >= 0 at a half, from w < 0 only above one), then
  // turn back.
  const auto signed_whole = static_cast<std::int64_t>(whole);
  const std::int64_t w = negative ? signed_whole + offset_steps : signed_whole - offset_steps;
  const std::int64_t rounded = w + ((w >= 0 ? at_half : above_half) ? 1 : 0);
  return negative ? -rounded : rounded;
}

float steps_to_float(std::int64_t steps, std::int64_t n) {
  constexpr std::uint64_t kLargest = (std::uint64_t{1} << 62) - 1u;
  AUV_EXPECTS(n > 0 && n < (std::int64_t{1} << 24));
  AUV_EXPECTS(steps > -(std::int64_t{1} << 62) && steps < (std::int64_t{1} << 62));
  if (steps == 0 || !(n > 0 && n < (std::int64_t{1} << 24))) {
    return 0.0f;  // a broken contract on n: no division by zero
  }
  const bool negative = steps < 0;
  const std::uint64_t magnitude =
      negative ? 0u - static_cast<std::uint64_t>(steps) : static_cast<std::uint64_t>(steps);
  const std::uint64_t a = magnitude < kLargest ? magnitude : kLargest;  // the shifts' room
  const auto d = static_cast<std::uint64_t>(n);
  // a * 2^k / d with at least 26 significant bits (24, a guard bit and more), the rest as
  // a sticky bit: enough to round once, correctly.
  const auto width_a = static_cast<int>(std::bit_width(a));
  const auto width_d = static_cast<int>(std::bit_width(d));
  const int want = 26 + width_d - width_a;
  const int room = 62 - width_a;
  const int k = want < 0 ? 0 : (want > room ? room : want);
  const std::uint64_t scaled = a << k;
  std::uint32_t remainder = 0;
  std::uint64_t q = divide(scaled, static_cast<std::uint32_t>(d), remainder);
  const bool sticky = remainder != 0;
  // Round q to 24 significant bits, to nearest, ties to even (a tie only without sticky).
  int exponent = -k;  // value = q * 2^exponent (before rounding)
  const auto width = static_cast<int>(std::bit_width(q));
  if (width > 24) {
    const auto drop = static_cast<std::uint32_t>(width - 24);
    const std::uint64_t rest = q & ((std::uint64_t{1} << drop) - 1u);
    const std::uint64_t half = std::uint64_t{1} << (drop - 1u);
    q >>= drop;
    exponent += static_cast<int>(drop);
    if (rest > half || (rest == half && (sticky || (q & 1u) != 0))) {
      ++q;
      if (q == (std::uint64_t{1} << 24)) {
        q >>= 1;
        ++exponent;
      }
    }
  } else {
    // Not reached: k gives q at least 25 bits (a < 2^62 leaves room for it). Kept so that
    // the bits below are built from a normalised q whatever happens.
    while (std::bit_width(q) < 24u) {
      q <<= 1;
      --exponent;
    }
  }
  // q in [2^23, 2^24): the float q * 2^exponent, built from its bits (normal for every
  // |steps| < 2^62 and n < 2^24).
  const auto biased = static_cast<std::uint32_t>(exponent + 23 + 127);
  const std::uint32_t bits =
      (negative ? 0x80000000u : 0u) | (biased << 23) | (static_cast<std::uint32_t>(q) & 0x7FFFFFu);
  return std::bit_cast<float>(bits);
}

}  // namespace auv::protocol
