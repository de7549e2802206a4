// A stranger on an in-process bus, for tests of the receive rule (docs/protocol.md,
// "Strangers on the bus"; docs/security.md): what it sends per 100 ms tick is up to the
// stranger (garbage: bus_garbage.hpp; recorded groups played back and forged ones:
// replay_attack.hpp), where it goes and when is this bus's job.
#pragma once

#include <cstdint>
#include <deque>
#include <span>
#include <vector>

#include "firmware/protocol/can_frame.hpp"
#include "hal/can_bus.hpp"

namespace auv::sim {

/// Bits a classic base data frame takes on the wire: 47 + 8 * DLC and the stuff bits this
/// very frame needs (SOF to the end of the CRC-15), interframe space included.
[[nodiscard]] std::uint32_t frame_bits_on_wire(const protocol::CanFrame& frame);

/// Someone else on the bus.
class Stranger {
 public:
  virtual ~Stranger() = default;
  /// A genuine frame on the bus (the simulator's or the node's), as a listener sees it.
  virtual void observe(const protocol::CanFrame& frame) { (void)frame; }
  /// What the stranger sends during the next 100 ms tick.
  [[nodiscard]] virtual std::vector<protocol::CanFrame> next_tick() = 0;
};

/// A stranger on the simulator's side of a bus (the in-process firmware's, say): for every
/// SYNC the simulator sends, the stranger's frames of one tick reach both the node (through
/// inner, whose receiver filters them as the node's kernel would) and the simulator (through
/// receive(), filtered with the simulator's filters); the stranger sees every genuine
/// frame first (observe()), as a listener on the bus would. kSpread: over the frames the tick
/// exchanges, so between a group's frames and their seal; kBurst: all of it right after
/// the SYNC, before its NAV_SEAL (as can-garbage --per-sync and can-attack do). Before the first
/// SYNC the start of the session gets one tick's worth as well.
class StrangerBus final : public hal::CanBus {
 public:
  enum class Timing : std::uint8_t { kSpread, kBurst };

  struct Stats {
    std::uint64_t frames = 0;        ///< the stranger's frames put on the bus
    std::uint64_t bits = 0;          ///< their bits on the wire
    std::uint64_t ticks = 0;         ///< SYNC frames seen
    std::uint64_t to_simulator = 0;  ///< of them, those that passed the simulator's filters
  };

  /// Contract: stranger outlives the bus.
  StrangerBus(hal::CanBus& inner, Stranger& stranger, Timing timing = Timing::kSpread);

  hal::IoStatus send(const hal::CanFrame& frame) override;
  hal::IoStatus receive(hal::CanFrame& frame, hal::Micros deadline_us) override;
  hal::IoStatus set_filters(std::span<const hal::CanFilter> filters) override;
  [[nodiscard]] const hal::CanBusCounters& counters() const override { return inner_.counters(); }

  [[nodiscard]] const Stats& stats() const { return stats_; }

 private:
  void new_tick();
  /// Puts this tick's share of garbage for one exchanged frame on the bus.
  void release();
  void put(const protocol::CanFrame& frame);

  hal::CanBus& inner_;
  Stranger& stranger_;
  Timing timing_;
  std::vector<protocol::CanFrame> tick_;  ///< this tick's frames not yet on the bus
  std::size_t released_ = 0;
  std::uint32_t exchanged_ = 0;        ///< genuine frames this tick
  std::uint32_t last_exchanged_ = 20;  ///< ... last tick (what this one will likely have)
  std::deque<protocol::CanFrame> to_simulator_;
  std::vector<hal::CanFilter> filters_;
  Stats stats_{};
};

}  // namespace auv::sim
