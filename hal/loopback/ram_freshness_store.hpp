// FreshnessStore in RAM (hal/freshness_store.hpp): for tests, the in-process bench and the
// QEMU images, where there is no storage that outlives the process. A "reboot" in a test is
// a new protocol object over the same store.
#pragma once

#include <array>

#include "hal/freshness_store.hpp"

namespace auv::hal {

class RamFreshnessStore final : public FreshnessStore {
 public:
  FreshnessStatus load(std::size_t sender, std::uint64_t& value) override;
  FreshnessStatus store(std::size_t sender, std::uint64_t value) override;
  /// How many stores reached the storage (what a flash page would wear by).
  [[nodiscard]] std::uint64_t writes() const { return writes_; }

 private:
  std::array<std::uint64_t, kMaxFreshnessSenders> values_{};
  std::array<bool, kMaxFreshnessSenders> stored_{};
  std::uint64_t writes_ = 0;
};

}  // namespace auv::hal
