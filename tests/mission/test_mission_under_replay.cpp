// The lockstep paper mission with a stranger who recorded an earlier flight of the same
// vehicle and plays it back, and forges groups from docs/protocol.md (issue 13 part 2,
// "What must hold"): the earlier flight's commands, navigation and node outputs, one
// recorded group of each stream per tick, and per tick a forged command group (CMD_MODE
// ABORT, a wild CMD_PARAM, a CMD_FRESHNESS sync) for the node and a forged output group
// (a wild ACT_COMMAND, NODE_STATUS in ABORT) for the simulator, each with the counter and
// freshness bits the next genuine group will carry and a random tag. Both sides go on from
// their stores as a vehicle would (the node reboots onto its store between flights, the
// simulator keeps its own), so the recording is of values they have used. The mission must
// fly as the clean one does, log byte for byte, with every rejection counted.
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include "hal/loopback/ram_freshness_store.hpp"
#include "host_sim/mission/in_process_firmware.hpp"
#include "host_sim/mission/mission_output.hpp"
#include "host_sim/mission/mission_runner.hpp"
#include "host_sim/mission/scenario.hpp"
#include "host_sim/tools/replay_attack.hpp"
#include "host_sim/tools/stranger_bus.hpp"
#include "tests/support/bus_key.hpp"

// CppUTest last: its leak-detection macros redefine new.
#include <CppUTest/TestHarness.h>

using namespace auv;
using namespace auv::sim;

namespace {

/// A stranger who only listens: the recording of a flight.
class Recorder final : public Stranger {
 public:
  void observe(const protocol::CanFrame& frame) override { frames.push_back(frame); }
  std::vector<protocol::CanFrame> next_tick() override { return {}; }
  std::vector<protocol::CanFrame> frames;
};

struct Flight {
  MissionResult result;
  std::string log;
};

Flight fly(hal::CanBus& bus, hal::FreshnessStore& sim_store, const Scenario& s) {
  std::ostringstream log;
  Flight f;
  f.result = run_mission_on(bus, true, {auv::test::test_bus_key(), sim_store}, s, MissionOptions{},
                            [&](const MissionTick& t) { write_log_row(log, t); });
  f.log = log.str();
  return f;
}

Scenario paper_spiral() {
  ScenarioResult loaded = load_scenario("paper-spiral", AUV_SCENARIO_DIR);
  CHECK_TRUE(loaded.ok);
  return loaded.scenario;
}

}  // namespace

TEST_GROUP(MissionUnderReplay){};

TEST(MissionUnderReplay, ARecordedFlightPlayedBackAndForgedGroupsChangeNothing) {
  const Scenario s = paper_spiral();
  hal::RamFreshnessStore node_store;
  hal::RamFreshnessStore sim_store;

  // The earlier flight, recorded.
  Recorder recorder;
  Flight first;
  {
    InProcessFirmware fw(CoreKind::kFloat, auv::test::kTestBusKeyBytes, node_store);
    StrangerBus bus(fw, recorder);
    first = fly(bus, sim_store, s);
  }
  STRCMP_EQUAL("", first.result.error.c_str());
  CHECK_TRUE(first.result.completed);
  const std::vector<RecordedGroup> groups = sealed_groups(recorder.frames);

  // The clean flight after it: both sides go on from their stores (the node rebooted).
  Flight clean;
  {
    InProcessFirmware fw(CoreKind::kFloat, auv::test::kTestBusKeyBytes, node_store);
    clean = fly(fw, sim_store, s);
  }
  STRCMP_EQUAL("", clean.result.error.c_str());
  CHECK_TRUE(clean.log == first.log);  // the freshness values are not the flight's business

  // The attacked flight.
  InProcessFirmware fw(CoreKind::kFloat, auv::test::kTestBusKeyBytes, node_store);
  ReplayAttack attack(groups, AttackPlan{});
  CHECK(attack.recorded(protocol::Stream::Cmd) > 0);
  CHECK(attack.recorded(protocol::Stream::Nav) > 1000);
  CHECK(attack.recorded(protocol::Stream::Node) > 1000);
  StrangerBus bus(fw, attack, StrangerBus::Timing::kBurst);
  const Flight attacked = fly(bus, sim_store, s);
  STRCMP_EQUAL("", attacked.result.error.c_str());
  CHECK_TRUE(attacked.result.completed);
  LONGS_EQUAL(clean.result.ticks, attacked.result.ticks);
  LONGS_EQUAL(0, attacked.result.failsafe_entries);
  CHECK_FALSE(attacked.result.aborted);
  CHECK_TRUE(attacked.log == clean.log);  // nothing played back or forged was acted on

  const ReplayAttack::Stats& a = attack.stats();
  CHECK(a.replayed_groups >= 3 * static_cast<std::uint64_t>(attacked.result.ticks));
  CHECK(a.forged_groups >= 2 * static_cast<std::uint64_t>(attacked.result.ticks));
  // The node refused what reached it: the played-back seals (stale: skipped, or rebuilt to
  // a value whose tag fails: bad seal) and every forged one.
  const protocol::RxCounters& rx = fw.rx_counters();
  CHECK(rx.bad_seal >= static_cast<std::uint32_t>(attacked.result.ticks));
  CHECK(rx.skipped_counter + rx.bad_seal >= 2u * static_cast<std::uint32_t>(attacked.result.ticks));
  std::printf(
      "\n  replayed %llu groups (%llu frames), forged %llu groups (%llu frames) over %d ticks\n"
      "  node rx: accepted %u, repeated %u, skipped %u, unsealed %u, bad seal %u, tags tried %u\n",
      static_cast<unsigned long long>(a.replayed_groups),
      static_cast<unsigned long long>(a.replayed_frames),
      static_cast<unsigned long long>(a.forged_groups),
      static_cast<unsigned long long>(a.forged_frames), attacked.result.ticks, rx.accepted,
      rx.repeated_counter, rx.skipped_counter, rx.unsealed, rx.bad_seal, rx.tags_tried);
}

TEST(MissionUnderReplay, ACandumpLogReadsBackAsItsFrames) {
  std::istringstream in(
      "(1766550000.000001) vcan0 080#C1020A000000\n"
      "(1766550000.000002) vcan0 20000004#0000000000000000\n"
      "(1766550000.000003) vcan0 116#00112233445566FF\n"
      "(1766550000.000004) vcan0 7FF#\n");
  const CandumpLog log = read_candump_log(in);
  STRCMP_EQUAL("", log.error.c_str());
  LONGS_EQUAL(3, log.frames.size());  // the error frame's 8-digit id is skipped
  LONGS_EQUAL(0x080, log.frames[0].id);
  LONGS_EQUAL(6, log.frames[0].dlc);
  LONGS_EQUAL(0x0A, log.frames[0].data[2]);
  LONGS_EQUAL(0xFF, log.frames[1].data[7]);
  LONGS_EQUAL(0, log.frames[2].dlc);
  std::istringstream bad("(1) vcan0 116#0011Z2\n");
  const CandumpLog refused = read_candump_log(bad);
  STRCMP_CONTAINS("line 1", refused.error.c_str());
}
