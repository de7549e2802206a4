// Transmit with a backlog.
#include "firmware/node/frame_sender.hpp"

namespace auv::node::inline AUV_CORE_VARIANT {

void FrameSender::flush() {
  protocol::CanFrame frame;
  while (!backlog_.empty()) {
    const hal::IoStatus status = bus_.send(backlog_.front());
    if (status == hal::IoStatus::kLater) {
      return;
    }
    if (status == hal::IoStatus::kError) {
      ++dropped_;
    }
    (void)backlog_.pop(frame);
  }
}

void FrameSender::seal(bool alone) {
  if (sequencer_.pending(protocol::ids::kNodeSeal) ||
      (alone && sequencer_.freshness_due(protocol::ids::kNodeSeal))) {
    for (const protocol::CanFrame& frame : sequencer_.seal(protocol::ids::kNodeSeal)) {
      (void)send_frame(frame);  // a drop is counted
    }
  }
}

hal::IoStatus FrameSender::send_frame(const protocol::CanFrame& frame) {
  flush();
  if (backlog_.empty()) {
    const hal::IoStatus status = bus_.send(frame);
    if (status == hal::IoStatus::kOk) {
      return status;
    }
    if (status == hal::IoStatus::kError) {
      ++dropped_;
      return status;
    }
  }
  // Behind the backlog (or refused just now): keep the order.
  if (!backlog_.push(frame)) {
    ++dropped_;
    return hal::IoStatus::kError;
  }
  return hal::IoStatus::kLater;
}

}  // namespace auv::node::inline AUV_CORE_VARIANT
