// Integer kernels of the fixed-point maths (q_math.hpp): each works in one internal format
// with 64-bit intermediates and knows nothing of the caller's fraction bits.
//
//   Q.30 = raw / 2^30 (|value| < 2), Q.32 = raw / 2^32; every kernel rounds to nearest.
// Accuracy of each kernel (derived in docs/fixed-point.md, measured in tests/fixed): a few
// units of 2^-30, far below the output LSB of any format the core uses (2^-16).
#pragma once

#include <cstdint>

namespace auv::core::fixed::detail {

inline constexpr std::int64_t kOneQ30 = std::int64_t{1} << 30;
inline constexpr std::int64_t kPiQ30 = 3373259426;                 ///< round(pi 2^30)
inline constexpr std::int64_t kHalfPiQ30 = 1686629713;             ///< round(pi/2 2^30)
inline constexpr std::int64_t kLog2eQ32 = 6196328019;              ///< round(log2(e) 2^32)
inline constexpr std::int64_t kTwoOverPiQ32 = 2734261102;          ///< round(2/pi 2^32)
inline constexpr std::uint64_t kTwoPiQ61 = 14488038916154245685u;  ///< round(2 pi 2^61)
inline constexpr std::int64_t kInverseTwoPiQ32 = 683565276;        ///< round(2^32 / (2 pi))

/// 2^f for f = f_q32 / 2^32 in [0, 1): a value in [2^30, 2^31) (Q.30).
[[nodiscard]] std::uint32_t exp2_fraction_q30(std::uint32_t f_q32);

/// sin(r) and cos(r) in Q.30 for |r| <= pi/4 (r in Q.30). sin is odd and cos even exactly.
struct SinCos {
  std::int32_t sin_q30;
  std::int32_t cos_q30;
};
[[nodiscard]] SinCos sincos_q30(std::int32_t r_q30);

/// atan(t) in Q.30 for t in [0, 1] (t in Q.30, 0..2^30): a value in [0, pi/4].
[[nodiscard]] std::int32_t atan_unit_q30(std::int64_t t_q30);

/// round(sqrt(n)) (to nearest): up to 2^32.
[[nodiscard]] std::uint64_t isqrt_rounded(std::uint64_t n);

}  // namespace auv::core::fixed::detail
