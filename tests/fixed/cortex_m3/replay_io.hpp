// The NavSample log's header and records as bytes, and a line of text in a fixed buffer:
// what the Cortex-M3 images and their host twins share, with no core type in it (no heap,
// no printf, no floating point).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "firmware/app/baremetal/nav_log_bytes.hpp"

namespace auv::fixed_replay {

// The log's bytes are the bare-metal replays' (firmware/app/baremetal/nav_log_bytes.hpp).
using baremetal::nav_log::kHeaderBytes;
using baremetal::nav_log::kRecordBytes;
using baremetal::nav_log::load_u32;
using baremetal::nav_log::record_count;

/// A line of text in a fixed buffer (no heap, no printf).
class Line {
 public:
  void text(const char* s) {
    while (*s != '\0' && n_ + 1 < buffer_.size()) {
      buffer_[n_++] = *s++;
    }
    buffer_[n_] = '\0';
  }
  void integer(std::int64_t v) {
    std::array<char, 24> digits{};
    std::size_t k = 0;
    const bool negative = v < 0;
    auto u = negative ? 0u - static_cast<std::uint64_t>(v) : static_cast<std::uint64_t>(v);
    do {
      digits[k++] = static_cast<char>('0' + u % 10u);
      u /= 10u;
    } while (u != 0u);
    if (negative) {
      digits[k++] = '-';
    }
    char out[24] = {};
    for (std::size_t i = 0; i < k; ++i) {
      out[i] = digits[k - 1 - i];
    }
    text(out);
  }
  [[nodiscard]] const char* c_str() const { return buffer_.data(); }

 private:
  std::array<char, 96> buffer_{};
  std::size_t n_ = 0;
};

}  // namespace auv::fixed_replay
