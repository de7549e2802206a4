// The node's fixed-point build (node::fx::Node, the code of the Cortex-M3 image) for the
// simulator, which is compiled against the float core: a translation unit sees one build of
// the core, so the fixed node lives behind this interface of build-neutral types, made in
// fixed_node_host.cpp (compiled with AUV_CORE_FIXED, auv_mission_fixed_node).
#pragma once

#include <memory>

#include "firmware/node/node_parameters.hpp"
#include "firmware/protocol/key_ring.hpp"
#include "firmware/protocol/rx_checker.hpp"
#include "hal/can_bus.hpp"
#include "hal/clock.hpp"
#include "hal/freshness_store.hpp"

namespace auv::sim {

class FixedNodeHost {
 public:
  virtual ~FixedNodeHost() = default;
  /// Runs every tick the frames the node was sent call for (lockstep: a SYNC runs its tick).
  virtual void run(hal::Micros now_us) = 0;
  [[nodiscard]] virtual const protocol::RxCounters& rx_counters() const = 0;
  [[nodiscard]] virtual protocol::NodeMode mode() const = 0;
};

/// The fixed node on `bus`, booted with `config` (with the defaults when it refuses them,
/// which always boot). Contract: the references outlive it.
[[nodiscard]] std::unique_ptr<FixedNodeHost> make_fixed_node_host(hal::CanBus& bus,
                                                                  hal::Clock& clock,
                                                                  protocol::KeyRing& keys,
                                                                  hal::FreshnessStore& store,
                                                                  const node::NodeConfig& config);

}  // namespace auv::sim
