// Fixed-capacity FIFO of CAN frames (a ring buffer): the loopback bus's receive queue and
// the node's transmit backlog. Capacity lives in the type; nothing allocates.
#pragma once

#include <array>
#include <cstddef>

#include "firmware/protocol/can_frame.hpp"

namespace auv::hal {

template <std::size_t kCapacity>
class FrameQueue {
 public:
  static_assert(kCapacity > 0, "a queue needs room for one frame");

  /// Appends at the back; false (and nothing changes) when full.
  [[nodiscard]] bool push(const protocol::CanFrame& frame) {
    if (count_ == kCapacity) {
      return false;
    }
    frames_[(head_ + count_) % kCapacity] = frame;
    ++count_;
    return true;
  }

  /// Removes the front into frame; false when empty.
  [[nodiscard]] bool pop(protocol::CanFrame& frame) {
    if (count_ == 0) {
      return false;
    }
    frame = frames_[head_];
    head_ = (head_ + 1) % kCapacity;
    --count_;
    return true;
  }

  /// The front frame. Contract: !empty().
  [[nodiscard]] const protocol::CanFrame& front() const { return frames_[head_]; }

  void clear() {
    head_ = 0;
    count_ = 0;
  }

  [[nodiscard]] std::size_t size() const { return count_; }
  [[nodiscard]] bool empty() const { return count_ == 0; }
  [[nodiscard]] bool full() const { return count_ == kCapacity; }
  [[nodiscard]] static constexpr std::size_t capacity() { return kCapacity; }

 private:
  std::array<protocol::CanFrame, kCapacity> frames_{};
  std::size_t head_ = 0;
  std::size_t count_ = 0;
};

}  // namespace auv::hal
