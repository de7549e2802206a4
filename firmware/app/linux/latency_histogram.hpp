// Fixed-bin histogram of durations for the exit report: 1 us bins up to 20 ms, 1 ms bins
// from there to 1 s, one overflow bin beyond, and the exact maximum. Static storage
// (about 85 KB); nothing allocates.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

namespace auv::app {

class LatencyHistogram {
 public:
  static constexpr std::int64_t kFineEnd_us = 20'000;       ///< 1 us bins below this
  static constexpr std::int64_t kCoarseEnd_us = 1'000'000;  ///< 1 ms bins below this
  static constexpr std::int64_t kCoarseBin_us = 1'000;

  void add(std::int64_t us) {
    const std::int64_t v = us < 0 ? 0 : us;
    ++bins_[index_of(v)];
    ++count_;
    if (v > max_us_) {
      max_us_ = v;
    }
  }

  [[nodiscard]] std::uint64_t count() const { return count_; }
  [[nodiscard]] std::int64_t max_us() const { return max_us_; }

  /// The lower edge of the bin holding the sample at this fraction (nearest rank): exact to
  /// 1 us below 20 ms, to 1 ms below 1 s; beyond, kCoarseEnd_us. 0 when empty.
  [[nodiscard]] std::int64_t percentile_us(double fraction) const {
    if (count_ == 0) {
      return 0;
    }
    const double wanted = fraction * static_cast<double>(count_);
    std::uint64_t seen = 0;
    for (std::size_t i = 0; i < bins_.size(); ++i) {
      seen += bins_[i];
      if (static_cast<double>(seen) >= wanted) {
        return lower_edge(i);
      }
    }
    return kCoarseEnd_us;
  }

 private:
  static constexpr std::size_t kFineBins = static_cast<std::size_t>(kFineEnd_us);
  static constexpr std::size_t kCoarseBins =
      static_cast<std::size_t>((kCoarseEnd_us - kFineEnd_us) / kCoarseBin_us);

  static std::size_t index_of(std::int64_t v) {
    if (v < kFineEnd_us) {
      return static_cast<std::size_t>(v);
    }
    if (v < kCoarseEnd_us) {
      return kFineBins + static_cast<std::size_t>((v - kFineEnd_us) / kCoarseBin_us);
    }
    return kFineBins + kCoarseBins;
  }
  static std::int64_t lower_edge(std::size_t i) {
    if (i < kFineBins) {
      return static_cast<std::int64_t>(i);
    }
    if (i < kFineBins + kCoarseBins) {
      return kFineEnd_us + static_cast<std::int64_t>(i - kFineBins) * kCoarseBin_us;
    }
    return kCoarseEnd_us;
  }

  std::array<std::uint32_t, kFineBins + kCoarseBins + 1> bins_{};
  std::uint64_t count_ = 0;
  std::int64_t max_us_ = 0;
};

}  // namespace auv::app
