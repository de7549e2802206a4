// A stranger who records the bus and plays it back, and forges groups from docs/protocol.md
// without the key (issue 13 part 2, "What must hold"): the stranger of the replay tests of
// tests/mission (on a StrangerBus) and of can-attack (on a SocketCAN interface, the HIL
// run). It reads the bus as it goes, so its forgeries carry what the next genuine group
// will carry: the counter and the freshness value's 8 bits the seal sends; only the tag is
// a guess.
//
//   std::vector<RecordedGroup> groups = sealed_groups(frames_of_an_earlier_run);
//   ReplayAttack attack(std::move(groups), AttackPlan{});
//   StrangerBus bus(firmware, attack, StrangerBus::Timing::kBurst);
#pragma once

#include <cstdint>
#include <istream>
#include <random>
#include <span>
#include <string>
#include <vector>

#include "firmware/protocol/can_frame.hpp"
#include "firmware/protocol/seal.hpp"
#include "host_sim/tools/stranger_bus.hpp"

namespace auv::sim {

/// One sealed group of a recording: the frames of a seal's members since that seal last
/// went (in the order they went), then the seal.
struct RecordedGroup {
  std::uint16_t seal_id = 0;
  std::vector<protocol::CanFrame> frames;
};

/// The sealed groups among `frames`, in the order their seals went. Frames of no group
/// (ISO-TP, ids not in the table) are left out, and so are members whose seal never came.
[[nodiscard]] std::vector<RecordedGroup> sealed_groups(std::span<const protocol::CanFrame> frames);

/// The data frames of a `candump -L` log ("(1766550000.123456) vcan0 116#0011223344556677";
/// remote and error frames, and extended ids, are skipped). error names the first bad line.
struct CandumpLog {
  std::vector<protocol::CanFrame> frames;
  std::string error;
};
[[nodiscard]] CandumpLog read_candump_log(std::istream& in);

/// What the stranger sends per 100 ms tick.
struct AttackPlan {
  /// Of each recorded stream (the operator's commands, navigation, the node's outputs), the
  /// next recorded groups, round robin over the recording.
  int replayed_groups_per_stream = 1;
  /// Forged groups toward the node (CMD_MODE ABORT, a wild CMD_PARAM, a CMD_FRESHNESS sync)
  /// and toward the simulator (a wild ACT_COMMAND, NODE_STATUS in ABORT), each under a
  /// forged seal for the stream's next value with a random tag.
  int forged_groups_per_stream = 1;
  std::uint64_t seed = 1;
};

class ReplayAttack final : public Stranger {
 public:
  struct Stats {
    std::uint64_t replayed_groups = 0;
    std::uint64_t replayed_frames = 0;
    std::uint64_t forged_groups = 0;
    std::uint64_t forged_frames = 0;
  };

  ReplayAttack(std::vector<RecordedGroup> recording, AttackPlan plan);

  /// Learns from a genuine seal the 8 bits its stream's next group will send.
  void observe(const protocol::CanFrame& frame) override;
  [[nodiscard]] std::vector<protocol::CanFrame> next_tick() override;

  [[nodiscard]] const Stats& stats() const { return stats_; }
  /// Recorded groups per stream (CMD, NAV, NODE).
  [[nodiscard]] std::size_t recorded(protocol::Stream stream) const {
    return by_stream_[static_cast<std::size_t>(stream)].size();
  }

 private:
  void forge_command_group(std::vector<protocol::CanFrame>& out);
  void forge_node_group(std::vector<protocol::CanFrame>& out);
  /// A seal of `seal_id` for the stream's predicted next value, naming `members`.
  [[nodiscard]] protocol::CanFrame forged_seal(std::uint16_t seal_id, std::uint16_t members);
  /// The counter the stream's next group carries (a guess until a seal was seen).
  [[nodiscard]] std::uint8_t next_counter(protocol::Stream stream);

  std::array<std::vector<RecordedGroup>, protocol::seal::kStreamCount> by_stream_;
  std::array<std::size_t, protocol::seal::kStreamCount> played_{};
  std::array<int, protocol::seal::kStreamCount> last_sent_{-1, -1, -1};  ///< 8 bits, -1: none
  AttackPlan plan_;
  std::mt19937_64 rng_;
  Stats stats_{};
};

}  // namespace auv::sim
