// auv-fw's node loop, for either build of the node: main() (compiled with the float core)
// opens the bus, the key and the freshness store and hands them to the build --core chose.
// fly_node.cpp is compiled once per build, each into its own namespace.
#pragma once

#include <csignal>

#include "firmware/app/linux/options.hpp"
#include "firmware/protocol/key_ring.hpp"
#include "hal/can_bus.hpp"
#include "hal/clock.hpp"
#include "hal/freshness_store.hpp"
#include "hal/loopback/loopback_bus.hpp"

namespace auv::app {

struct FlyContext {
  const Options& options;
  hal::CanBus& bus;  ///< the node's: SocketCAN or the loopback's b side
  hal::Clock& clock;
  protocol::KeyRing& keys;
  hal::FreshnessStore& freshness;
  hal::LoopbackBus& loopback;              ///< the stand-in vehicle's bus (a side) on the loopback
  const volatile std::sig_atomic_t& stop;  ///< SIGINT / SIGTERM seen
};

/// Boots the node, runs it until a stop or a limit, prints the report. The exit code.
namespace fl {
int fly_node(const FlyContext& context);  ///< the float core's node
}
namespace fx {
int fly_node(const FlyContext& context);  ///< the fixed-point build's (the Cortex-M3 image's)
}

}  // namespace auv::app
