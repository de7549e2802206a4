// The NavSample log's bytes, with no core type in them: the header's magic and sizes and
// the little-endian words. nav_record.hpp (the float records), replay_log.hpp (the
// bare-metal replays' reading) and tests/fixed/cortex_m3/replay_io.hpp (the fixed-point
// replays) all read the log through this.
//
//   header   8 bytes "AUVNAV01", uint32 record count, uint32 record size (68)
//   record   16 float32 in NavSample order, uint32 flags (bit 0: valid)
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

namespace auv::baremetal::nav_log {

inline constexpr std::array<char, 8> kMagic = {'A', 'U', 'V', 'N', 'A', 'V', '0', '1'};
inline constexpr std::size_t kHeaderBytes = 16;
inline constexpr std::size_t kFloats = 16;
inline constexpr std::size_t kRecordBytes = kFloats * 4 + 4;

inline std::uint32_t load_u32(std::span<const std::uint8_t> b, std::size_t at) {
  return static_cast<std::uint32_t>(b[at]) | (static_cast<std::uint32_t>(b[at + 1]) << 8) |
         (static_cast<std::uint32_t>(b[at + 2]) << 16) |
         (static_cast<std::uint32_t>(b[at + 3]) << 24);
}

inline void store_u32(std::span<std::uint8_t> b, std::size_t at, std::uint32_t v) {
  for (std::size_t i = 0; i < 4; ++i) {
    b[at + i] = static_cast<std::uint8_t>(v >> (8 * i));
  }
}

/// The header's record count; -1 when the magic or the record size is wrong.
inline std::int64_t record_count(std::span<const std::uint8_t, kHeaderBytes> h) {
  for (std::size_t i = 0; i < kMagic.size(); ++i) {
    if (h[i] != static_cast<std::uint8_t>(kMagic[i])) {
      return -1;
    }
  }
  return load_u32(h, 12) == kRecordBytes ? std::int64_t{load_u32(h, 8)} : -1;
}

}  // namespace auv::baremetal::nav_log
