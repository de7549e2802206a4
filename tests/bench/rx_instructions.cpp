// Instruction counts of the receive side, for callgrind (callgrind_rx.sh): each measured_*
// function runs kRounds of one job and is the only thing callgrind collects in its run
// (--toggle-collect). The jobs:
//   verify     the stateless checks of one 8-byte frame (id, DLC, CRC-8, ranges): what a
//              frame cost before seals, with the counter rule on top
//   nav_group  one tick of the simulator's NAV group through a receiver: SYNC, six NAV
//              frames, NAV_SEAL (held, matched, released)
//   node_group one tick of the node's outputs through a receiver: ACT_COMMAND, six TLM,
//              NODE_STATUS, NODE_SEAL
//   encode     the sender's side without seals: the seven NAV-group frames encoded
//   seal       the sender's side: the seven NAV-group frames encoded and their seal
//   garbage    one garbage frame (bus_garbage.hpp's mix, 30 % forged) through a receiver
//              that holds an established NAV stream
#include <cstdio>
#include <string_view>
#include <utility>
#include <vector>

#include "firmware/protocol/codec.hpp"
#include "firmware/protocol/rx_checker.hpp"
#include "firmware/protocol/signal_codec.hpp"
#include "firmware/protocol/tx_sequencer.hpp"
#include "hal/loopback/ram_freshness_store.hpp"
#include "host_sim/tools/bus_garbage.hpp"
#include "tests/support/bus_key.hpp"

namespace {

namespace p = auv::protocol;

constexpr int kRounds = 1000;
volatile unsigned g_sink = 0;

/// The group's frames, then what seal() sends (the stream's sync or request, the seal).
std::vector<p::CanFrame> sealed(std::vector<p::CanFrame> frames, const p::SealFrames& seal) {
  frames.insert(frames.end(), seal.begin(), seal.end());
  return frames;
}

std::vector<p::CanFrame> nav_group(p::TxSequencer& tx, std::uint32_t tick) {
  const float t = static_cast<float>(tick) * 0.1f;
  std::vector<p::CanFrame> frames{tx.encode(p::NavPosition{t, -t, true}).frame,
                                  tx.encode(p::NavDepth{5.0f + 0.01f * t, true}).frame,
                                  tx.encode(p::NavAttitude{0.01f, -0.02f, 1.0f, true}).frame,
                                  tx.encode(p::NavBodyVelocity{1.8f, 0.01f, 0.0f, true}).frame,
                                  tx.encode(p::NavBodyRates{0.0f, 0.001f, 0.05f, true}).frame,
                                  tx.encode(p::NavGroundVelocity{1.2f, 1.3f, 0.0f, true}).frame,
                                  tx.encode(p::Sync{tick}).frame};
  return sealed(std::move(frames), tx.seal(p::ids::kNavSeal));
}

std::vector<p::CanFrame> node_group(p::TxSequencer& tx) {
  std::vector<p::CanFrame> frames{
      tx.encode(p::ActCommand{1500.0f, 1500.0f, 0.1f, -0.05f}).frame,
      tx.encode(p::TlmTracking{0.01f, 0.002f, 0.003f}).frame,
      tx.encode(p::TlmAdaptive{0.2f, 0.1f, 0.1f}).frame,
      tx.encode(p::TlmSteering{0.05f, 0.2f}).frame,
      tx.encode(p::TlmGuidance{123.0f, 12.0f, false}).frame,
      tx.encode(p::TlmHeading{1.0f, 1.0f, 1.0f}).frame,
      tx.encode(p::TlmControl{300.0f, 0.01f, 1.8f, false, false, false, false}).frame,
      tx.encode(p::NodeStatus{p::NodeMode::Run, 0, 400, 900, 0}).frame};
  return sealed(std::move(frames), tx.seal(p::ids::kNodeSeal));
}

[[gnu::noinline]] void measured_verify(const std::vector<p::CanFrame>& frames) {
  unsigned sink = 0;
  for (int r = 0; r < kRounds; ++r) {
    sink += static_cast<unsigned>(p::verify(frames[static_cast<std::size_t>(r) % frames.size()]));
  }
  g_sink = sink;
}

[[gnu::noinline]] void measured_groups(p::RxChecker& rx,
                                       const std::vector<std::vector<p::CanFrame>>& groups) {
  unsigned sink = 0;
  for (const auto& g : groups) {
    for (const p::CanFrame& f : g) {
      sink += static_cast<unsigned>(rx.check(f));
    }
  }
  g_sink = sink;
}

[[gnu::noinline]] void measured_seal(p::TxSequencer& tx) {
  unsigned sink = 0;
  for (int r = 0; r < kRounds; ++r) {
    for (const p::CanFrame& f : nav_group(tx, static_cast<std::uint32_t>(r))) {
      sink += f.data[0];
    }
  }
  g_sink = sink;
}

[[gnu::noinline]] void measured_encode() {
  unsigned sink = 0;
  for (int r = 0; r < kRounds; ++r) {
    const float t = static_cast<float>(r) * 0.1f;
    sink += p::encode(p::NavPosition{t, -t, true}, 0).frame.data[0];
    sink += p::encode(p::NavDepth{5.0f + 0.01f * t, true}, 0).frame.data[0];
    sink += p::encode(p::NavAttitude{0.01f, -0.02f, 1.0f, true}, 0).frame.data[0];
    sink += p::encode(p::NavBodyVelocity{1.8f, 0.01f, 0.0f, true}, 0).frame.data[0];
    sink += p::encode(p::NavBodyRates{0.0f, 0.001f, 0.05f, true}, 0).frame.data[0];
    sink += p::encode(p::NavGroundVelocity{1.2f, 1.3f, 0.0f, true}, 0).frame.data[0];
    sink += p::encode(p::Sync{static_cast<std::uint32_t>(r)}, 0).frame.data[0];
  }
  g_sink = sink;
}

[[gnu::noinline]] void measured_garbage(p::RxChecker& rx, const std::vector<p::CanFrame>& frames) {
  unsigned sink = 0;
  for (const p::CanFrame& f : frames) {
    sink += static_cast<unsigned>(rx.check(f));
  }
  g_sink = sink;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string_view job = argc > 1 ? argv[1] : "";
  // The simulator's NAV stream into the node, the node's stream into the simulator, with
  // the freshness in RAM (a first boot of both: the first group carries a sync).
  const auv::crypto::CmacKey key(auv::test::kTestBusKeyBytes);
  auv::hal::RamFreshnessStore sender_store;
  auv::hal::RamFreshnessStore receiver_store;
  const bool node_side = job == "node_group";
  p::TxSequencer tx(key, sender_store, node_side ? p::Node::Autopilot : p::Node::Sim);
  p::RxChecker rx(key, receiver_store, node_side ? p::Node::Sim : p::Node::Autopilot);
  if (job == "verify") {
    std::vector<p::CanFrame> frames = nav_group(tx, 1);
    frames.resize(6);  // the NAV frames (five of 8 bytes, NAV_DEPTH of 5)
    measured_verify(frames);
  } else if (job == "nav_group" || job == "node_group") {
    std::vector<std::vector<p::CanFrame>> groups;
    for (int r = 0; r < kRounds; ++r) {
      groups.push_back(job == "nav_group" ? nav_group(tx, static_cast<std::uint32_t>(r))
                                          : node_group(tx));
    }
    std::size_t frames = 0;
    for (const auto& g : groups) {
      frames += g.size();
    }
    measured_groups(rx, groups);
    if (rx.counters().accepted != frames) {
      std::fprintf(stderr, "error: not every group was released\n");
      return 1;
    }
  } else if (job == "encode") {
    measured_encode();
  } else if (job == "seal") {
    measured_seal(tx);
  } else if (job == "garbage") {
    for (int r = 0; r < 3; ++r) {
      for (const p::CanFrame& f : nav_group(tx, static_cast<std::uint32_t>(r))) {
        (void)rx.check(f);
      }
    }
    auv::sim::GarbageSource source(5);
    std::vector<p::CanFrame> frames;
    for (int r = 0; r < kRounds; ++r) {
      frames.push_back(source.next());
    }
    measured_garbage(rx, frames);
  } else {
    std::fprintf(stderr,
                 "usage: rx_instructions verify|nav_group|node_group|encode|seal|garbage\n");
    return 2;
  }
  std::printf("%d rounds\n", kRounds);
  return 0;
}
