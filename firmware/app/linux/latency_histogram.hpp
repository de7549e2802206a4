// Fixed-bin histogram of durations for the exit report: 1 us bins up to 20 ms, the rest in
// one overflow bin, plus the exact maximum. Static storage; nothing allocates.
#pragma once

#include <array>
#include <cstdint>

namespace auv::app {

class LatencyHistogram {
 public:
  static constexpr std::int64_t kBins = 20'000;

  void add(std::int64_t us) {
    const std::int64_t v = us < 0 ? 0 : us;
    ++bins_[static_cast<std::size_t>(v < kBins ? v : kBins)];
    ++count_;
    if (v > max_us_) {
      max_us_ = v;
    }
  }

  [[nodiscard]] std::uint64_t count() const { return count_; }
  [[nodiscard]] std::int64_t max_us() const { return max_us_; }

  /// Smallest value with at least fraction of the samples at or below it (the overflow bin
  /// reports kBins, "20 ms or more"); 0 when empty.
  [[nodiscard]] std::int64_t percentile_us(double fraction) const {
    if (count_ == 0) {
      return 0;
    }
    const double wanted = fraction * static_cast<double>(count_);
    std::uint64_t seen = 0;
    for (std::int64_t i = 0; i <= kBins; ++i) {
      seen += bins_[static_cast<std::size_t>(i)];
      if (static_cast<double>(seen) >= wanted) {
        return i;
      }
    }
    return kBins;
  }

 private:
  std::array<std::uint32_t, kBins + 1> bins_{};
  std::uint64_t count_ = 0;
  std::int64_t max_us_ = 0;
};

}  // namespace auv::app
