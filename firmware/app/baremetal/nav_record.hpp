// The binary NavSample log the replay reads (written on the host by auv-nav-record,
// read on the target through semihosting and on the host by auv-nav-replay).
//
//   header   8 bytes "AUVNAV01", uint32 record count, uint32 record size (68)
//   record   16 float32 in NavSample order (time_s .. ground_down_mps), uint32 flags
//            (bit 0: valid); everything little-endian
//
// Plain bytes so that the file means the same on x86-64, aarch64 and Cortex-M.
#pragma once

#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <span>

#include "firmware/app/baremetal/nav_log_bytes.hpp"
#include "firmware/core/autopilot/nav_sample.hpp"
#if defined(AUV_CORE_FIXED)
#include "firmware/core/fixed/q_convert.hpp"
#endif

namespace auv::baremetal::nav_record {

using nav_log::kFloats;
using nav_log::kHeaderBytes;
using nav_log::kMagic;
using nav_log::kRecordBytes;

struct Header {
  std::uint32_t count = 0;
  bool ok = false;  ///< magic and record size as expected
};

namespace detail {

using nav_log::load_u32;
using nav_log::store_u32;

// The NavSample fields in file order; F gets each float by reference.
template <class Sample, class F>
void visit_floats(Sample& s, F&& f) {
  f(s.time_s);
  f(s.north_m);
  f(s.east_m);
  f(s.depth_m);
  f(s.roll_rad);
  f(s.pitch_rad);
  f(s.yaw_rad);
  f(s.surge_mps);
  f(s.sway_mps);
  f(s.heave_mps);
  f(s.roll_rate_rps);
  f(s.pitch_rate_rps);
  f(s.yaw_rate_rps);
  f(s.ground_north_mps);
  f(s.ground_east_mps);
  f(s.ground_down_mps);
}

}  // namespace detail

static_assert(sizeof(float) == 4 && sizeof(core::Real) == 4, "the log stores float32");

inline void encode_header(std::uint32_t count, std::span<std::uint8_t, kHeaderBytes> out) {
  for (std::size_t i = 0; i < kMagic.size(); ++i) {
    out[i] = static_cast<std::uint8_t>(kMagic[i]);
  }
  detail::store_u32(out, 8, count);
  detail::store_u32(out, 12, static_cast<std::uint32_t>(kRecordBytes));
}

inline Header decode_header(std::span<const std::uint8_t, kHeaderBytes> in) {
  const std::int64_t count = nav_log::record_count(in);
  Header h;
  h.ok = count >= 0;
  h.count = h.ok ? static_cast<std::uint32_t>(count) : 0;
  return h;
}

#if !defined(AUV_CORE_FIXED)  // the log is written from the float core's samples
inline void encode(const core::NavSample& sample, std::span<std::uint8_t, kRecordBytes> out) {
  std::size_t at = 0;
  detail::visit_floats(sample, [&](const core::Real& v) {
    detail::store_u32(out, at, std::bit_cast<std::uint32_t>(v));
    at += 4;
  });
  detail::store_u32(out, at, sample.valid ? 1u : 0u);
}
#endif

/// The sample in the core's build: its floats as they are, or (the fixed build) each float
/// as the nearest Q15.16 from its bits, as the fixed core's boundary converts them.
inline core::NavSample decode(std::span<const std::uint8_t, kRecordBytes> in) {
  core::NavSample sample;
  std::size_t at = 0;
  detail::visit_floats(sample, [&](core::Real& v) {
#if defined(AUV_CORE_FIXED)
    v = core::fixed::from_float_bits<core::Real>(detail::load_u32(in, at));
#else
    v = std::bit_cast<core::Real>(detail::load_u32(in, at));
#endif
    at += 4;
  });
  sample.valid = (detail::load_u32(in, at) & 1u) != 0;
  return sample;
}

}  // namespace auv::baremetal::nav_record
