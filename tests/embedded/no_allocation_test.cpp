// No allocation after start-up: with operator new / delete and the malloc family replaced
// by counting versions (counting_allocator.cpp), 10,000 autopilot steps per controller
// configuration, fed the recorded paper-mission NavSamples (over and over, with a reset
// at each start), together with
// the protocol work of a tick (NAV frames checked and decoded, ACT frame encoded), must
// allocate nothing. A plain executable, not CppUTest: its leak detector replaces
// operator new itself. Exit 0 on success.
//
//   no_allocation_test <nav.bin>
#include <array>
#include <cstdio>
#include <fstream>
#include <vector>

#include "firmware/app/baremetal/nav_record.hpp"
#include "firmware/core/autopilot/autopilot.hpp"
#include "firmware/core/guidance/paper_mission.hpp"
#include "firmware/protocol/protocol.hpp"
#include "hal/loopback/ram_freshness_store.hpp"
#include "tests/embedded/counting_allocator.hpp"
#include "tests/support/bus_key.hpp"

namespace core = auv::core;
namespace proto = auv::protocol;
namespace rec = auv::baremetal::nav_record;

namespace {

constexpr int kSteps = 10'000;

// Read before counting starts: the vector and the stream allocate, and may.
std::vector<core::NavSample> read_log(const char* path) {
  std::vector<core::NavSample> samples;
  std::ifstream in(path, std::ios::binary);
  std::array<std::uint8_t, rec::kHeaderBytes> header{};
  if (!in.read(reinterpret_cast<char*>(header.data()), header.size())) {
    return samples;
  }
  const rec::Header h = rec::decode_header(header);
  for (std::uint32_t i = 0; h.ok && i < h.count; ++i) {
    std::array<std::uint8_t, rec::kRecordBytes> record{};
    if (!in.read(reinterpret_cast<char*>(record.data()), record.size())) {
      return {};
    }
    samples.push_back(rec::decode(record));
  }
  return samples;
}

// The protocol work of one tick: what the node will do around the step (a NAV group in,
// tagged and verified; ACT_COMMAND out, tagged).
float protocol_tick(const core::NavSample& nav, const core::ActuatorCommand& command,
                    proto::TxSequencer& sim_tx, proto::RxChecker& node_rx,
                    proto::TxSequencer& node_tx) {
  proto::NavPosition position;
  position.north_m = nav.north_m;
  position.east_m = nav.east_m;
  position.valid = nav.valid;
  const proto::Encoded frame = sim_tx.encode(position);
  float checksum = 0.0f;
  (void)node_rx.check(frame.frame);
  for (const proto::CanFrame& f : sim_tx.seal(proto::ids::kNavSeal)) {
    if (node_rx.check(f) == proto::RxStatus::kOk) {
      for (const proto::CommittedFrame& c : node_rx.committed()) {
        checksum += proto::decode<proto::NavPosition>(c).message.north_m;
      }
    }
  }
  proto::ActCommand act;
  act.port_rpm = command.rpm_port;
  act.starboard_rpm = command.rpm_stbd;
  act.rudder_rad = command.rudder_rad;
  act.stern_plane_rad = command.stern_rad;
  checksum += static_cast<float>(node_tx.encode(act).frame.data[0]);
  for (const proto::CanFrame& f : node_tx.seal(proto::ids::kNodeSeal)) {
    checksum += static_cast<float>(f.data[7]);
  }
  return checksum;
}

bool run(const char* name, core::ControllerKind kind, core::GainPreset gains,
         const std::vector<core::NavSample>& samples) {
  // Start-up: configuration and path (allowed to allocate; they do not either).
  static core::Autopilot autopilot;
  static const auv::crypto::CmacKey key(auv::test::kTestBusKeyBytes);
  static auv::hal::RamFreshnessStore sim_store;
  static auv::hal::RamFreshnessStore node_store;
  proto::TxSequencer sim_tx(key, sim_store, proto::Node::Sim);
  proto::RxChecker node_rx(key, node_store, proto::Node::Autopilot);
  proto::TxSequencer node_tx(key, node_store, proto::Node::Autopilot);
  const core::guidance::SegmentResult spiral = core::guidance::make_paper_spiral();
  if (autopilot.configure(core::AutopilotConfig::make(kind, gains)) != core::AutopilotError::kOk ||
      autopilot.set_path({&spiral.segment, 1}) != core::AutopilotError::kOk) {
    std::printf("FAIL %s: start-up refused\n", name);
    return false;
  }

  auv::test::reset_allocation_counts();
  float checksum = 0.0f;
  int complete_ticks = 0;
  for (int k = 0; k < kSteps; ++k) {
    const std::size_t i = static_cast<std::size_t>(k) % samples.size();
    if (i == 0 && k > 0) {
      autopilot.reset();  // the log starts over: so does the mission (a run-time reset)
    }
    const core::AutopilotOutput out = autopilot.step(samples[i]);
    checksum += protocol_tick(samples[i], out.command, sim_tx, node_rx, node_tx);
    complete_ticks += out.status == core::AutopilotStatus::kComplete ? 1 : 0;
  }
  const auv::test::AllocationCounts n = auv::test::allocation_counts();
  const bool ok = n.total() == 0;
  std::printf(
      "%s %s: %d steps + protocol ticks: new %zu, delete %zu, malloc %zu, free %zu "
      "(%d ticks at the path's end; checksum %.3f)\n",
      ok ? "ok  " : "FAIL", name, kSteps, n.news, n.deletes, n.mallocs, n.frees, complete_ticks,
      static_cast<double>(checksum));
  return ok;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: no_allocation_test <nav.bin>\n");
    return 2;
  }
  const std::vector<core::NavSample> samples = read_log(argv[1]);
  if (samples.empty()) {
    std::fprintf(stderr, "error: %s is not a NavSample log\n", argv[1]);
    return 1;
  }
  bool ok = auv::test::allocation_hooks_are_live();
  ok = run("adaptive/tuned", core::ControllerKind::kAdaptive, core::GainPreset::kTuned, samples) &&
       ok;
  ok = run("adaptive/paper", core::ControllerKind::kAdaptive, core::GainPreset::kPaper, samples) &&
       ok;
  ok = run("baseline/tuned", core::ControllerKind::kBaseline, core::GainPreset::kTuned, samples) &&
       ok;
  std::printf("%s\n", ok ? "no allocation after start-up" : "ALLOCATION AFTER START-UP");
  return ok ? 0 : 1;
}
