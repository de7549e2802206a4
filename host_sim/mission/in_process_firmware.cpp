// The in-process firmware.
#include "host_sim/mission/in_process_firmware.hpp"

#include <cstdlib>
#include <random>

namespace auv::sim {
namespace {

/// Boots `n` with `config`, else with the defaults (which always boot).
void boot(node::Node& n, const node::NodeConfig& config) {
  if (n.boot(config) != node::BootResult::kOk) {
    (void)n.boot(node::NodeConfig{});
  }
}

}  // namespace

crypto::Aes128Key random_bus_key() {
  std::random_device random;
  crypto::Aes128Key key{};
  for (std::uint8_t& b : key) {
    b = static_cast<std::uint8_t>(random());
  }
  return key;
}

InProcessFirmware::InProcessFirmware(CoreKind core, const crypto::Aes128Key& key)
    : InProcessFirmware(node::NodeConfig{}, core, key) {}

InProcessFirmware::InProcessFirmware(const node::NodeConfig& config, CoreKind core,
                                     const crypto::Aes128Key& key)
    : keys_(key, 0, key_store_), node_store_(freshness_), core_(core) {
  start(config);
}

InProcessFirmware::InProcessFirmware(CoreKind core, const crypto::Aes128Key& key,
                                     hal::FreshnessStore& node_store)
    : keys_(key, 0, key_store_), node_store_(node_store), core_(core) {
  start(node::NodeConfig{});
}

void InProcessFirmware::start(const node::NodeConfig& config) {
  (void)bus_.b().set_filters(node::kNodeFilters);  // as auv-fw does
  if (core_ == CoreKind::kFixed) {
    fixed_node_ = make_fixed_node_host(bus_.b(), clock_, keys_, node_store_, config);
  } else {
    float_node_.emplace(bus_.b(), clock_, keys_, node_store_);
    boot(*float_node_, config);
    float_source_.emplace(*float_node_, bus_.b(), clock_);
  }
}

const node::Node& InProcessFirmware::node() const {
  if (!float_node_) {
    std::abort();  // a programming error: the fixed core's node has another type
  }
  return *float_node_;
}

const protocol::RxCounters& InProcessFirmware::rx_counters() const {
  return float_node_ ? float_node_->rx_counters() : fixed_node_->rx_counters();
}

void InProcessFirmware::run_node() {
  if (float_source_) {
    while (float_source_->service(clock_.now_us()).ticked) {
    }
  } else {
    fixed_node_->run(clock_.now_us());
  }
}

hal::IoStatus InProcessFirmware::send(const hal::CanFrame& frame) {
  hal::IoStatus status = bus_.a().send(frame);
  if (status == hal::IoStatus::kLater) {
    run_node();  // the node's queue is full: let it read, then the frame fits
    status = bus_.a().send(frame);
  }
  return status;
}

hal::IoStatus InProcessFirmware::receive(hal::CanFrame& frame, hal::Micros deadline_us) {
  if (bus_.a().pending() == 0) {
    run_node();
  }
  return bus_.a().receive(frame, deadline_us);
}

hal::IoStatus InProcessFirmware::set_filters(std::span<const hal::CanFilter> filters) {
  return bus_.a().set_filters(filters);
}

}  // namespace auv::sim
