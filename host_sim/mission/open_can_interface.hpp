// Opening the simulator's CAN interface, with the message an operator needs when it fails.
#pragma once

#include <cstring>
#include <string>

#include "hal/linux/socketcan_bus.hpp"

namespace auv::sim {

/// Opens `iface` on `bus`: empty when it did, else a message that names the interface and
/// the cause ("cannot open CAN interface 'vcan0': ... (No such device)").
[[nodiscard]] inline std::string open_can_interface(hal::SocketCanBus& bus,
                                                    const std::string& iface) {
  const hal::SocketCanBus::OpenResult r = bus.open(iface.c_str());
  if (r.ok()) {
    return {};
  }
  return "cannot open CAN interface '" + iface + "': " + hal::SocketCanBus::describe(r.error) +
         " (" + std::strerror(r.errno_value) + ")";
}

}  // namespace auv::sim
