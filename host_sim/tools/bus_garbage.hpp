// Strangers on the bus, for tests of the receive rule (docs/protocol.md, "Strangers on the
// bus"): frames of any id, length and content, a share of them made to pass every check a
// frame can pass on its own (the table's DLC, values in range, a correct E2E CRC: the CRC
// is public), at a load given as a fraction of a bitrate. Deterministic for a seed.
//
//   GarbageSource garbage(7);
//   const protocol::CanFrame f = garbage.next();   // ~90 bits on the wire on average
//
// GarbageBus puts such a sender on the in-process bus of tests/mission; can-garbage
// (can_garbage.cpp) puts one on a SocketCAN interface for the HIL test.
#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <random>
#include <span>
#include <vector>

#include "firmware/protocol/can_frame.hpp"
#include "hal/can_bus.hpp"

namespace auv::sim {

/// What the garbage is made of; the shares add up to 1.
struct GarbageMix {
  double any_id = 0.4;       ///< a random 11-bit id, DLC 0..8, random bytes
  double protocol_id = 0.3;  ///< an id of the table (both directions), DLC 0..8, random bytes
  double forged = 0.3;       ///< an id of the table, its DLC, random values inside every
                             ///< signal's range, a correct E2E header with a random counter
};

/// Bits a classic base data frame takes on the wire: 47 + 8 * DLC and the stuff bits this
/// very frame needs (SOF to the end of the CRC-15), interframe space included.
[[nodiscard]] std::uint32_t frame_bits_on_wire(const protocol::CanFrame& frame);

class GarbageSource {
 public:
  /// ids: what the protocol-id and forged frames use; empty: every id of the table.
  explicit GarbageSource(std::uint64_t seed, GarbageMix mix = {},
                         std::span<const std::uint16_t> ids = {});

  [[nodiscard]] protocol::CanFrame next();

 private:
  protocol::CanFrame random_bytes(std::uint32_t id, std::uint8_t dlc);
  protocol::CanFrame forged(std::uint16_t id);

  std::mt19937_64 rng_;
  GarbageMix mix_;
  std::vector<std::uint16_t> ids_;
};

/// The garbage of one 100 ms tick at load x bitrate: frames until their bits reach
/// load x bitrate x 0.1 s.
[[nodiscard]] std::vector<protocol::CanFrame> garbage_for_one_tick(GarbageSource& source,
                                                                   double load,
                                                                   std::uint32_t bitrate_bps);

/// A stranger on the simulator's side of a bus (the in-process firmware's, say): for every
/// SYNC the simulator sends, one tick's worth of garbage reaches both the node (through
/// inner, whose receiver filters it as the node's kernel would) and the simulator (through
/// receive(), filtered with the simulator's filters). kSpread: over the frames the tick
/// exchanges, so between a group's frames and their seal; kBurst: all of it right after
/// the SYNC, before its NAV_SEAL (as can-garbage --per-sync does). Before the first SYNC
/// the start of the session gets one tick's worth as well.
class GarbageBus final : public hal::CanBus {
 public:
  enum class Timing : std::uint8_t { kSpread, kBurst };

  struct Stats {
    std::uint64_t frames = 0;        ///< garbage frames put on the bus
    std::uint64_t bits = 0;          ///< their bits on the wire
    std::uint64_t ticks = 0;         ///< SYNC frames seen
    std::uint64_t to_simulator = 0;  ///< garbage frames that passed the simulator's filters
  };

  GarbageBus(hal::CanBus& inner, GarbageSource source, double load, std::uint32_t bitrate_bps,
             Timing timing = Timing::kSpread);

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
  GarbageSource source_;
  double load_;
  std::uint32_t bitrate_bps_;
  Timing timing_;
  std::vector<protocol::CanFrame> tick_;  ///< this tick's garbage not yet on the bus
  std::size_t released_ = 0;
  std::uint32_t exchanged_ = 0;        ///< genuine frames this tick
  std::uint32_t last_exchanged_ = 20;  ///< ... last tick (what this one will likely have)
  std::deque<protocol::CanFrame> to_simulator_;
  std::vector<hal::CanFilter> filters_;
  Stats stats_{};
};

}  // namespace auv::sim
