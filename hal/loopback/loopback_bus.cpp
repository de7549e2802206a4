// The in-memory bus.
#include "hal/loopback/loopback_bus.hpp"

namespace auv::hal {

LoopbackBus::LoopbackBus() {
  a_.peer_ = &b_;
  b_.peer_ = &a_;
}

bool LoopbackBus::Endpoint::accepts(std::uint32_t id) const {
  if (filter_count_ == 0) {
    return true;
  }
  for (std::size_t i = 0; i < filter_count_; ++i) {
    if (filter_accepts(filters_[i], id)) {
      return true;
    }
  }
  return false;
}

IoStatus LoopbackBus::Endpoint::send(const CanFrame& frame) {
  if (frame.id > protocol::kMaxStandardId || frame.dlc > protocol::kMaxDlc) {
    ++counters_.tx_errors;
    return IoStatus::kError;
  }
  if (peer_->accepts(frame.id)) {
    if (!peer_->queue_.push(frame)) {
      ++counters_.tx_later;
      return IoStatus::kLater;
    }
  }
  ++counters_.tx_frames;
  return IoStatus::kOk;
}

IoStatus LoopbackBus::Endpoint::receive(CanFrame& frame, Micros /*deadline_us*/) {
  if (!queue_.pop(frame)) {
    return IoStatus::kLater;
  }
  ++counters_.rx_frames;
  return IoStatus::kOk;
}

IoStatus LoopbackBus::Endpoint::set_filters(std::span<const CanFilter> filters) {
  if (filters.size() > kMaxCanFilters) {
    return IoStatus::kError;
  }
  filter_count_ = filters.size();
  for (std::size_t i = 0; i < filter_count_; ++i) {
    filters_[i] = filters[i];
  }
  return IoStatus::kOk;
}

}  // namespace auv::hal
