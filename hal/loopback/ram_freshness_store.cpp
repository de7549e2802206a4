// FreshnessStore in RAM.
#include "hal/loopback/ram_freshness_store.hpp"

namespace auv::hal {

FreshnessStatus RamFreshnessStore::load(std::size_t sender, std::uint64_t& value) {
  if (sender >= kMaxFreshnessSenders) {
    return FreshnessStatus::kBadSender;
  }
  if (!stored_[sender]) {
    return FreshnessStatus::kMissing;
  }
  value = values_[sender];
  return FreshnessStatus::kOk;
}

FreshnessStatus RamFreshnessStore::store(std::size_t sender, std::uint64_t value) {
  if (sender >= kMaxFreshnessSenders) {
    return FreshnessStatus::kBadSender;
  }
  values_[sender] = value;
  stored_[sender] = true;
  ++writes_;
  return FreshnessStatus::kOk;
}

}  // namespace auv::hal
