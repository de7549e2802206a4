// Lockstep and real-time tick sources.
#include "firmware/node/tick_source.hpp"

namespace auv::node {
namespace {

/// How long receive may wait: to the deadline, or briefly when frames are waiting to go.
hal::Micros receive_deadline(const Node& node, const hal::Clock& clock, hal::Micros deadline_us) {
  if (!node.has_backlog()) {
    return deadline_us;
  }
  const hal::Micros soon = clock.now_us() + kBacklogRetry_us;
  return soon < deadline_us ? soon : deadline_us;
}

}  // namespace

SyncTick SyncTickSource::service(hal::Micros deadline_us) {
  SyncTick result;
  protocol::CanFrame frame;
  for (std::uint32_t i = 0; i < kMaxReceivesPerService && !result.ticked; ++i) {
    node_.flush();
    const hal::IoStatus status = bus_.receive(frame, receive_deadline(node_, clock_, deadline_us));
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
    t.node_time_us = static_cast<hal::Micros>(h.sync_tick) * Node::kPeriod_us;
    t.index = h.sync_tick;
    t.started_us = received_us;
    node_.tick(t);
    node_.flush();
    result.ticked = true;
    result.cycle_us = clock_.now_us() - received_us;
    if (result.cycle_us > Node::kPeriod_us) {
      node_.add_overruns(1);
    }
  }
  node_.flush();
  return result;
}

void RealtimeTickSource::receive_until_deadline() {
  protocol::CanFrame frame;
  for (std::uint32_t i = 0; i < kMaxReceivesPerService; ++i) {
    node_.flush();
    const hal::IoStatus status = bus_.receive(frame, receive_deadline(node_, clock_, deadline_us_));
    if (status == hal::IoStatus::kOk) {
      (void)node_.handle(frame);  // SYNC is checked and counted, but does not drive the tick
      continue;
    }
    // kLater before the deadline: a signal, or the backlog retry; a loopback bus never
    // waits, so only the backlog keeps this loop going.
    if (status == hal::IoStatus::kLater && node_.has_backlog() && clock_.now_us() < deadline_us_) {
      continue;
    }
    return;
  }
}

RealtimeTick RealtimeTickSource::run_one() {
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

}  // namespace auv::node
