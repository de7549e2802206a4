// Strangers on the bus, for tests of the receive rule (docs/protocol.md, "Strangers on the
// bus"): frames of any id, length and content, a share of them made to pass every check a
// frame can pass on its own (the table's DLC, values in range, a correct E2E CRC: the CRC
// is public), at a load given as a fraction of a bitrate. Deterministic for a seed.
//
//   GarbageSource garbage(7);
//   const protocol::CanFrame f = garbage.next();   // ~90 bits on the wire on average
//
// GarbageStranger puts such a sender on the in-process bus of tests/mission (a StrangerBus);
// can-garbage (can_garbage.cpp) puts one on a SocketCAN interface for the HIL test.
#pragma once

#include <cstddef>
#include <cstdint>
#include <random>
#include <span>
#include <utility>
#include <vector>

#include "firmware/protocol/can_frame.hpp"
#include "hal/can_bus.hpp"
#include "host_sim/tools/stranger_bus.hpp"

namespace auv::sim {

/// What the garbage is made of; the shares add up to 1.
struct GarbageMix {
  double any_id = 0.4;       ///< a random 11-bit id, DLC 0..8, random bytes
  double protocol_id = 0.3;  ///< an id of the table (both directions), DLC 0..8, random bytes
  double forged = 0.3;       ///< an id of the table, its DLC, random values inside every
                             ///< signal's range, a correct E2E header with a random counter
};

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

/// The garbage stranger of a StrangerBus: one tick's worth of garbage per tick.
class GarbageStranger final : public Stranger {
 public:
  GarbageStranger(GarbageSource source, double load, std::uint32_t bitrate_bps)
      : source_(std::move(source)), load_(load), bitrate_bps_(bitrate_bps) {}
  std::vector<protocol::CanFrame> next_tick() override {
    return garbage_for_one_tick(source_, load_, bitrate_bps_);
  }

 private:
  GarbageSource source_;
  double load_;
  std::uint32_t bitrate_bps_;
};

}  // namespace auv::sim
