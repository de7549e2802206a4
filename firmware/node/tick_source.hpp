// The two tick sources that drive a node: what decides when its tick runs.
//
// sync      lockstep: the SYNC frame from the simulator drives the tick (node time = SYNC
//           tick * 100 ms), so a run is deterministic and as fast as both sides compute.
// realtime  the node's own 10 Hz clock: absolute deadlines (next = previous + 100 ms),
//           frames handled while waiting, a deadline missed by more than a period counted
//           as an overrun and skipped (no burst to make up for them), node time = the deadline.
// Both use only hal interfaces; the Linux executable and the in-process bench share them.
#pragma once

#include <cstdint>

#include "firmware/node/node.hpp"
#include "hal/can_bus.hpp"
#include "hal/clock.hpp"

namespace auv::node {

/// Most receive calls per service, so a babbling bus cannot starve the tick.
inline constexpr std::uint32_t kMaxReceivesPerService = 512;
/// With frames in the transmit backlog, receive waits no longer than this before retrying.
inline constexpr hal::Micros kBacklogRetry_us = 1'000;

struct SyncTick {
  bool ticked = false;       ///< a SYNC came and its tick ran
  hal::Micros cycle_us = 0;  ///< the tick's duration [us], SYNC received to outputs sent
};

class SyncTickSource {
 public:
  SyncTickSource(Node& node, hal::CanBus& bus, hal::Clock& clock)
      : node_(node), bus_(bus), clock_(clock) {}

  /// Handles frames until a SYNC has run its tick, or none arrives by deadline_us, or the
  /// bus fails. A tick longer than the period counts as an overrun.
  SyncTick service(hal::Micros deadline_us);

 private:
  Node& node_;
  hal::CanBus& bus_;
  hal::Clock& clock_;
};

struct RealtimeTick {
  hal::Micros lateness_us = 0;  ///< wake-up after the deadline [us] (scheduling jitter)
  hal::Micros cycle_us = 0;     ///< the tick's duration [us]
  std::uint32_t missed = 0;     ///< deadlines skipped after it (overruns)
};

class RealtimeTickSource {
 public:
  RealtimeTickSource(Node& node, hal::CanBus& bus, hal::Clock& clock,
                     hal::Micros period_us = Node::kPeriod_us)
      : node_(node), bus_(bus), clock_(clock), period_us_(period_us) {}

  /// The first deadline is one period from now.
  void start() { deadline_us_ = clock_.now_us() + period_us_; }

  /// Handles frames until the next deadline, sleeps to it, runs one tick.
  RealtimeTick run_one();

  [[nodiscard]] hal::Micros next_deadline_us() const { return deadline_us_; }

 private:
  void receive_until_deadline();

  Node& node_;
  hal::CanBus& bus_;
  hal::Clock& clock_;
  hal::Micros period_us_;
  hal::Micros deadline_us_ = 0;
  std::uint32_t index_ = 0;
};

}  // namespace auv::node
