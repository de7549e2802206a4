// The node's fixed-point build behind FixedNodeHost: compiled with AUV_CORE_FIXED (through
// auv_node_fx), so that node::Node here is node::fx::Node on core::fx::Autopilot.
#include "host_sim/mission/fixed_node_host.hpp"

#include "firmware/node/node.hpp"
#include "firmware/node/tick_source.hpp"

#if !defined(AUV_CORE_FIXED)
#error "fixed_node_host.cpp is the fixed-point build's: compile it with AUV_CORE_FIXED"
#endif

namespace auv::sim {
namespace {

class Host final : public FixedNodeHost {
 public:
  Host(hal::CanBus& bus, hal::Clock& clock, protocol::KeyRing& keys, hal::FreshnessStore& store,
       const node::NodeConfig& config)
      : node_(bus, clock, keys, store), source_(node_, bus, clock) {
    if (node_.boot(config) != node::BootResult::kOk) {
      (void)node_.boot(node::NodeConfig{});
    }
  }
  void run(hal::Micros now_us) override {
    while (source_.service(now_us).ticked) {
    }
  }
  [[nodiscard]] const protocol::RxCounters& rx_counters() const override {
    return node_.rx_counters();
  }
  [[nodiscard]] protocol::NodeMode mode() const override { return node_.mode(); }

 private:
  node::Node node_;
  node::SyncTickSource source_;
};

}  // namespace

std::unique_ptr<FixedNodeHost> make_fixed_node_host(hal::CanBus& bus, hal::Clock& clock,
                                                    protocol::KeyRing& keys,
                                                    hal::FreshnessStore& store,
                                                    const node::NodeConfig& config) {
  return std::make_unique<Host>(bus, clock, keys, store, config);
}

}  // namespace auv::sim
