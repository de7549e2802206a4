// The NavSample log's header and records as bytes, and a line of text in a fixed buffer:
// what the Cortex-M3 images and their host twins share, with no core type in it (no heap,
// no printf, no floating point).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

namespace auv::fixed_replay {

inline constexpr std::size_t kHeaderBytes = 16;
inline constexpr std::size_t kRecordBytes = 16 * 4 + 4;

inline std::uint32_t load_u32(std::span<const std::uint8_t> b, std::size_t at) {
  return static_cast<std::uint32_t>(b[at]) | (static_cast<std::uint32_t>(b[at + 1]) << 8) |
         (static_cast<std::uint32_t>(b[at + 2]) << 16) |
         (static_cast<std::uint32_t>(b[at + 3]) << 24);
}

/// Record count of a log header; -1 when the magic "AUVNAV01" or the record size is wrong.
inline std::int64_t record_count(std::span<const std::uint8_t, kHeaderBytes> h) {
  constexpr char kMagic[8] = {'A', 'U', 'V', 'N', 'A', 'V', '0', '1'};
  for (std::size_t i = 0; i < 8; ++i) {
    if (h[i] != static_cast<std::uint8_t>(kMagic[i])) {
      return -1;
    }
  }
  return load_u32(h, 12) == kRecordBytes ? std::int64_t{load_u32(h, 8)} : -1;
}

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
