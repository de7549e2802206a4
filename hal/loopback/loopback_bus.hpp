// An in-memory CAN bus joining two endpoints, for tests and the in-process bench.
//
//   LoopbackBus bus;
//   hal::CanBus& sim = bus.a();   // what a sends, b receives, and the other way round
//   hal::CanBus& node = bus.b();
//
// Each endpoint owns a fixed-capacity receive queue. A frame goes into the peer's queue if
// it passes the peer's filters (else the bus carried it and nobody listened, as on a real
// bus); a full peer queue refuses it and send() says kLater, like SocketCAN's ENOBUFS.
// Frames arrive in the order they were sent. receive() never waits: with one thread there
// is nobody who could send meanwhile, so an empty queue is kLater at once whatever the
// deadline. Single-threaded: no locking.
#pragma once

#include <array>
#include <cstddef>
#include <span>

#include "hal/can_bus.hpp"
#include "hal/frame_queue.hpp"

namespace auv::hal {

class LoopbackBus {
 public:
  /// Frames each endpoint can hold unread: a tick's traffic (15 frames) with room for
  /// commands and acknowledgements.
  static constexpr std::size_t kQueueCapacity = 64;

  class Endpoint final : public CanBus {
   public:
    IoStatus send(const CanFrame& frame) override;
    IoStatus receive(CanFrame& frame, Micros deadline_us) override;
    IoStatus set_filters(std::span<const CanFilter> filters) override;
    [[nodiscard]] const CanBusCounters& counters() const override { return counters_; }

    /// Frames waiting in this endpoint's receive queue.
    [[nodiscard]] std::size_t pending() const { return queue_.size(); }

   private:
    friend class LoopbackBus;
    Endpoint() = default;
    [[nodiscard]] bool accepts(std::uint32_t id) const;

    Endpoint* peer_ = nullptr;
    FrameQueue<kQueueCapacity> queue_{};
    std::array<CanFilter, kMaxCanFilters> filters_{};
    std::size_t filter_count_ = 0;
    CanBusCounters counters_{};
  };

  LoopbackBus();
  LoopbackBus(const LoopbackBus&) = delete;
  LoopbackBus& operator=(const LoopbackBus&) = delete;

  [[nodiscard]] Endpoint& a() { return a_; }
  [[nodiscard]] Endpoint& b() { return b_; }
  [[nodiscard]] const Endpoint& a() const { return a_; }
  [[nodiscard]] const Endpoint& b() const { return b_; }

 private:
  Endpoint a_;
  Endpoint b_;
};

}  // namespace auv::hal
