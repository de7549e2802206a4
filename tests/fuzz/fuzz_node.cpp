// libFuzzer target: random frames into the node's input side, interleaved with ticks.
//
// Input: a sequence of 12-byte records, each one frame:
//   [0..1] id, little-endian, 16 bits; with flag bit 1 the low byte picks one of the ids
//          the node listens to instead (so commands and navigation are hit often)
//   [2]    dlc code 0..255
//   [3]    flags: bit 0 write the correct E2E CRC (into the range, holding and seal
//          paths); bit 1 pick a node id; bit 2 run a tick after this frame; bit 3 send a
//          complete, valid navigation set and its NAV_SEAL before that tick; bit 4 send
//          the harness's own well-formed CMD_MODE with the data's mode (1..3) and its
//          CMD_SEAL after this frame; bit 5 upload a well-formed one-segment mission over
//          ISO-TP (CRC right, values from the data bytes) after this frame
//   [4..11] data bytes
// The mission transfer's ids (0x600, 0x608) are among the node ids: its frames carry the
// ISO-TP PCI, not the E2E header, and bypass the receive checker.
// The node is booted with the paper spiral and asked for RUN first, so every mode is
// reachable. Properties (abort() on violation, which libFuzzer reports):
//   - every frame the node sends is well formed and sealed (a fresh checker holds each
//     and its NODE_SEAL releases all of them), and every tick ends with a sealed
//     NODE_STATUS giving the node's mode;
//   - the actuator command is within the limits (fins 20 deg, rpm the propeller limit);
//     in FAILSAFE and ABORT it is the failsafe command, in IDLE neutral;
//   - the node's receive counters add up to the frames it was given (but the mission
//     transfer's), and the mission link's add up; what the node sends on 0x608 is padded
//     ISO-TP; a mission it stored always passes its own check.
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "firmware/core/guidance/paper_mission.hpp"
#include "firmware/node/mission_check.hpp"
#include "firmware/node/node.hpp"
#include "firmware/protocol/codec.hpp"
#include "firmware/protocol/e2e.hpp"
#include "firmware/protocol/isotp.hpp"
#include "firmware/protocol/isotp_sender.hpp"
#include "firmware/protocol/key_change_wire.hpp"
#include "firmware/protocol/mission_wire.hpp"
#include "firmware/protocol/rx_checker.hpp"
#include "firmware/protocol/transfer_auth.hpp"
#include "firmware/protocol/tx_sequencer.hpp"
#include "hal/loopback/loopback_bus.hpp"
#include "hal/loopback/manual_clock.hpp"
#include "hal/loopback/ram_freshness_store.hpp"
#include "tests/support/bus_key.hpp"

namespace {

using namespace auv;
namespace p = protocol;

void require_at(bool condition, const char* what, int line) {
  if (!condition) {
    std::fprintf(stderr, "property violated (fuzz_node.cpp:%d): %s\n", line, what);
    std::abort();
  }
}
#define require(condition) require_at((condition), #condition, __LINE__)

constexpr std::uint16_t kNodeIds[] = {
    p::ids::kCmdMode,         p::ids::kCmdPath,      p::ids::kCmdParam,
    p::ids::kCmdSeal,         p::ids::kCmdFreshness, p::ids::kSync,
    p::ids::kNavPosition,     p::ids::kNavDepth,     p::ids::kNavAttitude,
    p::ids::kNavBodyVelocity, p::ids::kNavBodyRates, p::ids::kNavGroundVelocity,
    p::ids::kNavSeal,         p::ids::kNavOrigin,    p::ids::kNavFreshness,
    node::kMissionRxId,       node::kMissionTxId,
};

struct Harness {
  hal::LoopbackBus bus;
  hal::ManualClock clock{0};
  hal::RamFreshnessStore node_store;
  hal::RamFreshnessStore sim_store;
  auv::test::TestKeys node_keys;
  node::Node node{bus.b(), clock, node_keys.ring, node_store};
  // The well-formed frames of the harness itself, sealed with the test key.
  p::TxSequencer sim_tx{auv::test::test_bus_key(), sim_store, p::Node::Sim};
  // Checks everything the node sends (the simulator's receive side).
  p::RxChecker node_output{auv::test::test_bus_key(), sim_store, p::Node::Sim};
  std::uint32_t given = 0;             // frames handed to the node
  std::uint32_t given_mission = 0;     // of them, on the mission transfer's ids
  std::uint32_t given_mission_rx = 0;  // of them, on 0x600 (the node's receive id)
  std::uint32_t tick = 0;
  p::isotp::Sender<p::mission::kMaxMissionBytes + p::mission::kRequestTrailerBytes> operator_tx;
  std::uint32_t transfer_value = 0;  ///< the operator's transfer stream

  Harness() {
    (void)bus.b().set_filters(node::kNodeFilters);
    node::NodeConfig c;
    c.path_id = node::path_id::kPaperSpiral;
    require(node.boot(c) == node::BootResult::kOk);
    give(sim_tx.encode(p::CmdMode{p::ModeRequest::Run}).frame);
    give_all(sim_tx.seal(p::ids::kCmdSeal));
    p::isotp::SenderConfig sc;
    sc.tx_id = node::kMissionRxId;
    sc.rx_id = node::kMissionTxId;
    require(operator_tx.configure(sc));
  }

  /// A well-formed one-segment mission (its CRC right) with values from the data bytes,
  /// uploaded frame by frame; the node's flow control reaches the sender through drain().
  void upload(const std::uint8_t* d) {
    p::mission::WireMission w;
    w.id = d[0];
    w.speed_mmps = static_cast<std::uint16_t>(400 + 10 * d[1]);
    w.max_depth_cm = static_cast<std::uint16_t>(100 * d[2]);
    w.count = 1;
    p::mission::WireSegment& seg = w.segments[0];
    seg.kind = static_cast<p::mission::SegmentKind>(d[3] % 3);
    const auto v = [d](int i) {
      return static_cast<std::int32_t>(static_cast<std::int8_t>(d[i])) * 100;
    };
    seg.north0_cm = v(4), seg.east0_cm = v(5), seg.down0_cm = 500 + v(6), seg.north1_cm = v(7);
    seg.centre_north_cm = v(4), seg.centre_east_cm = v(5);
    seg.radius_cm = static_cast<std::uint32_t>(d[6]) * 100u;
    seg.sweep_urad = static_cast<std::uint32_t>(d[7]) * 50000u;
    seg.start_down_cm = 500 + v(6);
    // Sealed for the transfer with the operator's next value (transfer_auth.hpp), so the
    // fuzzer reaches the node's decoding and check, not only its tag check.
    std::array<std::uint8_t, p::mission::kMaxMissionBytes + p::mission::kRequestTrailerBytes>
        bytes{};
    const std::size_t encoded = p::mission::encode(w, bytes);
    require(encoded > 0);
    send_request(bytes, encoded, 0);
  }

  /// A key change (key_change_wire.hpp) whose id and wrapped key come from the data bytes,
  /// sealed under the test key, naming key id 0 or (d[0] bit 7) 1: the node's decoding, id
  /// and unwrap checks. A random wrap passes RFC 3394's check with a chance of 2^-64, so
  /// the key never changes and the harness's seals stay good.
  void key_change(const std::uint8_t* d) {
    std::array<std::uint8_t, p::mission::kMaxMissionBytes + p::mission::kRequestTrailerBytes>
        bytes{};
    bytes[0] = p::mission::kServiceKeyChange;
    bytes[1] = static_cast<std::uint8_t>(d[0] % 3);
    for (std::size_t i = 0; i < p::mission::kWrappedKeyBytes; ++i) {
      bytes[2 + i] = static_cast<std::uint8_t>(d[1 + i % 7] + i);
    }
    // Now and then a request one byte long or short.
    const std::size_t length =
        p::mission::kKeyChangeBytes + (d[7] % 7 == 0 ? 1 : 0) - (d[7] % 7 == 1 ? 1 : 0);
    send_request(bytes, length, (d[0] & 0x80) != 0 ? 1 : 0);
  }

  /// Seals bytes[0, length) for the transfer with the operator's next value under the test
  /// key (named as key_id) and sends it frame by frame.
  template <std::size_t N>
  void send_request(std::array<std::uint8_t, N>& bytes, std::size_t length, std::uint8_t key_id) {
    const std::size_t n = p::mission::seal_request(auv::test::test_bus_key(), key_id,
                                                   ++transfer_value, bytes, length);
    require(n > 0);
    operator_tx.reset();
    require(operator_tx.start(std::span<const std::uint8_t>(bytes.data(), n),
                              static_cast<std::uint64_t>(clock.now_us())) ==
            p::isotp::TxError::kNone);
    for (int k = 0; k < 200; ++k) {
      p::CanFrame f;
      const p::isotp::TxStep step = operator_tx.next(static_cast<std::uint64_t>(clock.now_us()), f);
      if (step == p::isotp::TxStep::kFrame) {
        give(f);
      } else if (step == p::isotp::TxStep::kWaiting) {
        clock.advance(1000);  // the node's STmin
      } else {
        break;
      }
    }
  }

  void command(std::uint8_t byte) {
    const auto mode = static_cast<p::ModeRequest>(1 + byte % 3);
    give(sim_tx.encode(p::CmdMode{mode}).frame);
    give_all(sim_tx.seal(p::ids::kCmdSeal));
  }

  /// What a seal() sent: the stream's *_FRESHNESS frame, if any, and the seal.
  void give_all(const p::SealFrames& frames) {
    for (const p::CanFrame& f : frames) {
      give(f);
    }
  }
  void give(const p::CanFrame& f) {
    if (bus.a().send(f) == hal::IoStatus::kOk) {
      // Delivered only if it passed the node's filters.
      p::CanFrame in;
      while (bus.b().receive(in, 0) == hal::IoStatus::kOk) {
        (void)node.handle(in);
        ++given;
        if (in.id == node::kMissionRxId || in.id == node::kMissionTxId) {
          ++given_mission;
          given_mission_rx += in.id == node::kMissionRxId ? 1u : 0u;
        }
      }
    }
    drain(false);
  }

  void valid_navigation() {
    const core::guidance::StartPose pose = core::guidance::paper_start_pose();
    give(sim_tx.encode(p::NavPosition{pose.position.north_m, pose.position.east_m, true}).frame);
    give(sim_tx.encode(p::NavDepth{pose.position.down_m, true}).frame);
    give(sim_tx.encode(p::NavAttitude{0.0f, 0.0f, pose.heading_rad, true}).frame);
    give(sim_tx.encode(p::NavBodyVelocity{0.5f, 0.0f, 0.0f, true}).frame);
    give(sim_tx.encode(p::NavBodyRates{0.0f, 0.0f, 0.01f, true}).frame);
    give(sim_tx.encode(p::NavGroundVelocity{0.0f, 0.5f, 0.0f, true}).frame);
    give_all(sim_tx.seal(p::ids::kNavSeal));
  }

  void run_tick() {
    node::TickTime t;
    t.node_time_us = static_cast<hal::Micros>(tick) * node::Node::kPeriod_us;
    t.index = tick++;
    t.started_us = clock.now_us();
    node.tick(t);
    clock.advance(node::Node::kPeriod_us);
    drain(true);
  }

  /// Reads what the node sent; after a tick, checks the command and the status.
  void drain(bool after_tick) {
    p::CanFrame f;
    bool status_seen = false;
    bool act_seen = false;
    p::ActCommand act{};
    while (bus.a().receive(f, 0) == hal::IoStatus::kOk) {
      if (f.id == node::kMissionTxId) {  // the mission transfer: padded ISO-TP
        require(f.dlc == p::kMaxDlc && p::isotp::frame_type(f) != p::isotp::FrameType::kOther);
        operator_tx.on_frame(f, static_cast<std::uint64_t>(clock.now_us()));
        continue;
      }
      const p::RxStatus status = node_output.check(f);
      require(status == (f.id == p::ids::kNodeSeal ? p::RxStatus::kOk : p::RxStatus::kPending));
      for (const p::CanFrame& c : node_output.committed()) {
        if (c.id == p::ids::kActCommand) {
          act = p::decode<p::ActCommand>(c).message;
          act_seen = true;
        }
        if (c.id == p::ids::kNodeStatus) {
          require(p::decode<p::NodeStatus>(c).message.mode == node.mode());
          status_seen = true;
        }
      }
    }
    require(node_output.held() == 0);  // everything the node sent was sealed
    if (!after_tick) {
      return;
    }
    require(status_seen);
    const p::NodeMode mode = node.mode();
    require(act_seen == (mode != p::NodeMode::Boot));
    const core::CommandLimits& limits = node.autopilot().config().limits;
    const float fin = limits.fin_limit_rad + 2e-4f;  // one wire step of rounding
    require(std::fabs(act.rudder_rad) <= fin && std::fabs(act.stern_plane_rad) <= fin);
    require(std::fabs(act.port_rpm) <= limits.rpm_limit + 0.5f);
    require(std::fabs(act.starboard_rpm) <= limits.rpm_limit + 0.5f);
    if (mode == p::NodeMode::Failsafe) {
      require(act.port_rpm == 0.0f && act.starboard_rpm == 0.0f && act.rudder_rad == 0.0f);
      require(std::fabs(act.stern_plane_rad + node.parameters().failsafe_stern_rise_rad) <= 2e-4f);
    }
    if (mode == p::NodeMode::Abort) {
      // The ascent (core/autopilot/ascent.hpp): both propellers alike, at the climbing rpm,
      // the open-loop rpm or off; the fins within the ascent's travel.
      const core::AscentConfig ascent{};  // the harness boots with the defaults
      require(act.port_rpm == act.starboard_rpm);
      require(act.port_rpm == 0.0f || std::fabs(act.port_rpm - ascent.rpm) <= 0.5f ||
              std::fabs(act.port_rpm - ascent.open_loop_rpm) <= 0.5f);
      const float ascent_fin = ascent.fin_limit_rad + 2e-4f;
      require(std::fabs(act.rudder_rad) <= ascent_fin &&
              std::fabs(act.stern_plane_rad) <= ascent_fin);
    }
    if (mode == p::NodeMode::Idle) {
      require(act.port_rpm == 0.0f && act.starboard_rpm == 0.0f && act.rudder_rad == 0.0f &&
              act.stern_plane_rad == 0.0f);
    }
  }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  constexpr std::size_t kRecord = 12;
  Harness h;  // one per input: no state carries over between inputs
  for (std::size_t at = 0; at + kRecord <= size; at += kRecord) {
    const std::uint8_t* r = data + at;
    const std::uint8_t flags = r[3];
    p::CanFrame f;
    f.id = static_cast<std::uint32_t>(r[0] | (r[1] << 8));
    if ((flags & 0x02) != 0) {
      f.id = kNodeIds[r[0] % (sizeof kNodeIds / sizeof kNodeIds[0])];
    }
    f.dlc = r[2];
    std::memcpy(f.data.data(), r + 4, f.data.size());
    if ((flags & 0x01) != 0 && f.id <= p::kMaxStandardId && f.dlc >= 1 && f.dlc <= p::kMaxDlc) {
      f.data[0] = p::e2e::compute_crc(f);
    }
    h.give(f);
    if ((flags & 0x10) != 0) {
      h.command(r[4]);
    }
    if ((flags & 0x20) != 0) {
      h.upload(r + 4);
    }
    if ((flags & 0x40) != 0) {
      h.key_change(r + 4);
    }
    if ((flags & 0x04) != 0) {
      if ((flags & 0x08) != 0) {
        h.valid_navigation();
      }
      h.run_tick();
    }
  }
  const p::RxCounters& c = h.node.rx_counters();
  require(c.accepted + c.rejected() + h.node.rx_held() == h.given - h.given_mission);
  const node::MissionLinkCounters& m = h.node.mission_link().counters();
  require(m.messages <= h.given_mission_rx);
  require(m.missions_stored + m.missions_refused + m.requests_forged + m.requests_stale +
              m.requests_unknown_key + m.keys_changed + m.keys_refused <=
          m.messages);
  require(m.keys_changed == 0 && h.node.key_id() == 0);  // no fuzzed wrap is genuine
  if (h.node.mission_link().has_mission()) {
    const p::mission::DecodeResult stored =
        node::check_mission(h.node.mission_link().mission(), h.node.mission_link().limits());
    require(stored.result == p::mission::MissionResult::kOk);
  }
  return 0;
}
