// The two tick sources that drive a node: what decides when its tick runs.
//
// sync      lockstep: the SYNC frame from the simulator drives the tick (node time = SYNC
//           tick * 100 ms), so a run is deterministic and as fast as both sides compute.
// realtime  the node's own 10 Hz clock: absolute deadlines (next = previous + 100 ms),
//           frames handled while waiting, a deadline missed by more than a period counted
//           as an overrun and skipped (no burst to make up for them), node time = the deadline.
// Both use only hal interfaces; the Linux executable and the in-process bench share them.
// Templates on the node (node::Node of either build, or a test double) rather than an interface:
// the image check's stack bound follows direct calls, where an indirect call could be any function
// whose address is in a table (a virtual node made it assume flush -> tick).
#pragma once

#include <cstdint>

#include "firmware/core/variant.hpp"
#include "firmware/node/node.hpp"
#include "hal/can_bus.hpp"
#include "hal/clock.hpp"

namespace auv::node::inline AUV_CORE_VARIANT {

/// Most receive calls per service, so a babbling bus cannot starve the tick.
inline constexpr std::uint32_t kMaxReceivesPerService = 512;
/// With frames in the transmit backlog, receive waits no longer than this before retrying.
inline constexpr hal::Micros kBacklogRetry_us = 1'000;

struct SyncTick {
  bool ticked = false;       ///< a SYNC came and its tick ran
  hal::Micros cycle_us = 0;  ///< the tick's duration [us], SYNC received to outputs sent
};

/// How long receive may wait: to the deadline, or briefly when frames are waiting to go.
template <class N>
hal::Micros receive_deadline(const N& node, const hal::Clock& clock, hal::Micros deadline_us) {
  if (!node.has_backlog()) {
    return deadline_us;
  }
  const hal::Micros soon = clock.now_us() + kBacklogRetry_us;
  return soon < deadline_us ? soon : deadline_us;
}

template <class N>
class BasicSyncTickSource {
 public:
  BasicSyncTickSource(N& node, hal::CanBus& bus, hal::Clock& clock)
      : node_(node), bus_(bus), clock_(clock) {}

  /// Handles frames until a SYNC has run its tick, or none arrives by deadline_us, or the
  /// bus fails. A tick longer than the period counts as an overrun.
  SyncTick service(hal::Micros deadline_us) {
    SyncTick result;
    protocol::CanFrame frame;
    for (std::uint32_t i = 0; i < kMaxReceivesPerService && !result.ticked; ++i) {
      node_.flush();
      const hal::IoStatus status =
          bus_.receive(frame, receive_deadline(node_, clock_, deadline_us));
      if (status == hal::IoStatus::kLater) {
        if (node_.has_backlog() && clock_.now_us() < deadline_us) {
          continue;
        }
        break;
      }
      if (status == hal::IoStatus::kError) {
        break;
      }
      const hal::Micros received_us = clock_.now_us();
      const Handled h = node_.handle(frame);
      if (h.kind != FrameKind::kSync) {
        continue;
      }
      TickTime t;
      t.node_time_us = static_cast<hal::Micros>(h.sync_tick) * N::kPeriod_us;
      t.index = h.sync_tick;
      t.started_us = received_us;
      node_.tick(t);
      node_.flush();
      result.ticked = true;
      result.cycle_us = clock_.now_us() - received_us;
      if (result.cycle_us > N::kPeriod_us) {
        node_.add_overruns(1);
      }
    }
    node_.flush();
    return result;
  }

 private:
  N& node_;
  hal::CanBus& bus_;
  hal::Clock& clock_;
};

struct RealtimeTick {
  hal::Micros lateness_us = 0;  ///< wake-up after the deadline [us] (scheduling jitter)
  hal::Micros cycle_us = 0;     ///< the tick's duration [us]
  std::uint32_t missed = 0;     ///< deadlines skipped after it (overruns)
};

template <class N>
class BasicRealtimeTickSource {
 public:
  BasicRealtimeTickSource(N& node, hal::CanBus& bus, hal::Clock& clock,
                          hal::Micros period_us = N::kPeriod_us)
      : node_(node), bus_(bus), clock_(clock), period_us_(period_us) {}

  /// The first deadline is one period from now.
  void start() { deadline_us_ = clock_.now_us() + period_us_; }

  /// Handles frames until the next deadline, sleeps to it, runs one tick.
  RealtimeTick run_one() {
    receive_until_deadline();
    clock_.sleep_until(deadline_us_);
    RealtimeTick r;
    const hal::Micros woke_us = clock_.now_us();
    r.lateness_us = woke_us - deadline_us_;
    TickTime t;
    t.node_time_us = deadline_us_;
    t.index = index_++;
    t.started_us = woke_us;
    node_.tick(t);
    node_.flush();
    const hal::Micros end_us = clock_.now_us();
    r.cycle_us = end_us - woke_us;
    deadline_us_ += period_us_;
    while (deadline_us_ <= end_us) {  // missed: skip them, no burst to make up
      deadline_us_ += period_us_;
      ++r.missed;
    }
    node_.add_overruns(r.missed);
    return r;
  }

  [[nodiscard]] hal::Micros next_deadline_us() const { return deadline_us_; }

 private:
  void receive_until_deadline() {
    protocol::CanFrame frame;
    for (std::uint32_t i = 0; i < kMaxReceivesPerService; ++i) {
      node_.flush();
      const hal::IoStatus status =
          bus_.receive(frame, receive_deadline(node_, clock_, deadline_us_));
      if (status == hal::IoStatus::kOk) {
        (void)node_.handle(frame);  // SYNC is checked and counted, but does not drive the tick
        continue;
      }
      // kLater before the deadline: a signal, or the backlog retry; a loopback bus never
      // waits, so only the backlog keeps this loop going.
      if (status == hal::IoStatus::kLater && node_.has_backlog() &&
          clock_.now_us() < deadline_us_) {
        continue;
      }
      return;
    }
  }

  N& node_;
  hal::CanBus& bus_;
  hal::Clock& clock_;
  hal::Micros period_us_;
  hal::Micros deadline_us_ = 0;
  std::uint32_t index_ = 0;
};

/// The tick sources of the node on the float core.
using SyncTickSource = BasicSyncTickSource<Node>;
using RealtimeTickSource = BasicRealtimeTickSource<Node>;

}  // namespace auv::node::inline AUV_CORE_VARIANT
