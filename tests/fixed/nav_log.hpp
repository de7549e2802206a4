// The recorded paper-mission NavSamples (tests/embedded/data/paper_spiral_nav.bin, the
// format of firmware/app/baremetal/nav_record.hpp) for the fixed-point tests and tools.
#pragma once

#include <array>
#include <cstdint>
#include <fstream>
#include <vector>

#include "firmware/app/baremetal/nav_record.hpp"
#include "firmware/core/autopilot/nav_sample.hpp"

namespace auv::tests {

/// The samples of a log file; empty when it is missing or malformed.
inline std::vector<core::NavSample> load_nav_log(const char* path) {
  namespace rec = baremetal::nav_record;
  std::vector<core::NavSample> samples;
  std::ifstream in(path, std::ios::binary);
  std::array<std::uint8_t, rec::kHeaderBytes> header{};
  if (!in.read(reinterpret_cast<char*>(header.data()), header.size())) {
    return samples;
  }
  const rec::Header h = rec::decode_header(header);
  std::array<std::uint8_t, rec::kRecordBytes> record{};
  for (std::uint32_t i = 0; h.ok && i < h.count; ++i) {
    if (!in.read(reinterpret_cast<char*>(record.data()), record.size())) {
      break;
    }
    samples.push_back(rec::decode(record));
  }
  return samples;
}

#ifdef AUV_FIXED_NAV_LOG
/// The checked-in paper-mission log (path compiled in by tests/fixed/CMakeLists.txt).
inline std::vector<core::NavSample> load_paper_nav_log() {
  return load_nav_log(AUV_FIXED_NAV_LOG);
}
#endif

}  // namespace auv::tests
