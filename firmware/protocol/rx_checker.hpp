// Receive-side checker: the stateless frame checks plus the counter sequence per id, with
// one counter per rejection kind (they become NODE_RX_ERRORS telemetry).
//
// Counter rule per id: the first frame after start (or resynchronise()) is accepted; then
// only current == last + 1 (mod 16) is. A repeat is rejected and changes nothing; a jump
// is rejected and becomes the new reference, so the stream recovers on the next frame.
// Frames that fail id, DLC or CRC never touch the sequence state.
#pragma once

#include <array>
#include <cstdint>

#include "firmware/protocol/can_frame.hpp"
#include "firmware/protocol/messages.hpp"
#include "firmware/protocol/status.hpp"
#include "firmware/protocol/table.hpp"

namespace auv::protocol {

struct RxCounters {
  std::uint32_t accepted = 0;
  std::uint32_t unknown_id = 0;
  std::uint32_t wrong_dlc = 0;
  std::uint32_t bad_crc = 0;
  std::uint32_t repeated_counter = 0;
  std::uint32_t skipped_counter = 0;
  std::uint32_t out_of_range = 0;

  [[nodiscard]] std::uint32_t rejected() const {
    return unknown_id + wrong_dlc + bad_crc + repeated_counter + skipped_counter + out_of_range;
  }
};

class RxChecker {
 public:
  /// Checks one frame and counts the outcome. kOk means: decode<M>(frame) will succeed.
  [[nodiscard]] RxStatus check(const CanFrame& frame);

  [[nodiscard]] const RxCounters& counters() const { return counters_; }

  /// Forget every id's last counter (peer restarted, bus-off recovered).
  void resynchronise() { sequences_ = {}; }

 private:
  struct Sequence {
    std::uint8_t last = 0;
    bool seen = false;
  };
  void count(RxStatus status);

  std::array<Sequence, kMessageCount> sequences_{};
  RxCounters counters_{};
};

/// The rejection counts as the NODE_RX_ERRORS message (the encoder saturates them at 255).
[[nodiscard]] constexpr NodeRxErrors rx_errors_message(const RxCounters& c) {
  NodeRxErrors m;
  m.wrong_dlc = c.wrong_dlc;
  m.bad_crc = c.bad_crc;
  m.repeated_counter = c.repeated_counter;
  m.skipped_counter = c.skipped_counter;
  m.out_of_range = c.out_of_range;
  m.unknown_id = c.unknown_id;
  return m;
}

}  // namespace auv::protocol
