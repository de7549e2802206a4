// The recorded paper-mission NavSamples (tests/embedded/data/paper_spiral_nav.bin) for
// the autopilot benchmarks: real inputs, so the step takes its real branches.
#pragma once

#include <array>
#include <cstdint>
#include <fstream>
#include <vector>

#include "firmware/app/baremetal/nav_record.hpp"
#include "firmware/core/autopilot/nav_sample.hpp"

namespace auv::bench {

inline std::vector<core::NavSample> load_paper_log() {
  namespace rec = baremetal::nav_record;
  std::vector<core::NavSample> samples;
  std::ifstream in(AUV_NAV_LOG, std::ios::binary);
  std::array<std::uint8_t, rec::kHeaderBytes> header{};
  if (!in.read(reinterpret_cast<char*>(header.data()), header.size())) {
    return samples;
  }
  const rec::Header h = rec::decode_header(header);
  for (std::uint32_t i = 0; h.ok && i < h.count; ++i) {
    std::array<std::uint8_t, rec::kRecordBytes> record{};
    if (!in.read(reinterpret_cast<char*>(record.data()), record.size())) {
      break;
    }
    samples.push_back(rec::decode(record));
  }
  return samples;
}

}  // namespace auv::bench
