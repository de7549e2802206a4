// The stand-in vehicle of `auv-fw --bus loopback`: at rest at the paper mission's start
// pose, it sends the six NAV frames each tick (and SYNC in lockstep) and their NAV_SEAL,
// asks for RUN once (with its CMD_SEAL), and swallows what the node sends. It lets the firmware's
// loop, autopilot and real-time behaviour be tried where there is no CAN at all; auv-sim is the
// real counterpart.
#pragma once

#include <cstdint>

#include "firmware/protocol/tx_sequencer.hpp"
#include "hal/can_bus.hpp"
#include "hal/loopback/ram_freshness_store.hpp"

namespace auv::app {

class LoopbackStimulus {
 public:
  /// Contract: key outlives the stimulus.
  LoopbackStimulus(hal::CanBus& bus, const crypto::CmacKey& key)
      : bus_(bus), sequencer_(key, freshness_, protocol::Node::Sim) {}

  void request_run();
  /// The six NAV frames and SYNC join one group; seal_navigation() closes it.
  void send_navigation();
  void send_sync(std::uint32_t tick);
  void seal_navigation();
  /// Reads and discards everything the node sent.
  void drain();

 private:
  void send(const protocol::CanFrame& frame) {
    (void)bus_.send(frame);  // loopback queues hold a tick
  }

  hal::CanBus& bus_;
  hal::RamFreshnessStore freshness_{};
  protocol::TxSequencer sequencer_;
};

}  // namespace auv::app
