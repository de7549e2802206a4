// The host halves of the target replays read the NavSample log the targets read over
// semihosting: header checked, every record decoded (firmware/app/baremetal/nav_record.hpp).
#pragma once

#include <array>
#include <cstdint>
#include <fstream>
#include <vector>

#include "firmware/app/baremetal/nav_record.hpp"

namespace auv::test {

/// false when the file is missing, its header is not a NavSample log's, or it is short.
inline bool read_nav_log(const char* path, std::vector<core::NavSample>& samples) {
  namespace rec = baremetal::nav_record;
  std::ifstream in(path, std::ios::binary);
  std::array<std::uint8_t, rec::kHeaderBytes> header{};
  if (!in.read(reinterpret_cast<char*>(header.data()), header.size())) {
    return false;
  }
  const rec::Header h = rec::decode_header(header);
  if (!h.ok) {
    return false;
  }
  for (std::uint32_t i = 0; i < h.count; ++i) {
    std::array<std::uint8_t, rec::kRecordBytes> record{};
    if (!in.read(reinterpret_cast<char*>(record.data()), record.size())) {
      return false;
    }
    samples.push_back(rec::decode(record));
  }
  return true;
}

}  // namespace auv::test
