// The lockstep paper mission over the in-process bus with a stranger on it (issue 13):
// garbage of any id, length and content, the node's own ids, SYNC and the seals included,
// at 20 % of a 500 kbit/s bus per 100 ms tick. 30 % of it is forged: the table's DLC,
// values in range and a correct E2E CRC with a random counter, as anyone who reads
// docs/protocol.md can make. It reaches the node and the simulator alike, spread over the
// frames each tick exchanges. Both receivers act only on what a seal vouches for, so the
// mission must fly as the clean run does: metrics within 5 % (the issue's bound) and, as
// the design promises, the same log.
#include <cmath>
#include <cstdio>
#include <numbers>
#include <sstream>
#include <string>

#include "firmware/protocol/signal_codec.hpp"
#include "hal/loopback/ram_freshness_store.hpp"
#include "host_sim/mission/in_process_firmware.hpp"
#include "host_sim/mission/metrics.hpp"
#include "host_sim/mission/mission_output.hpp"
#include "host_sim/mission/mission_runner.hpp"
#include "host_sim/mission/scenario.hpp"
#include "host_sim/tools/bus_garbage.hpp"
#include "tests/support/bus_key.hpp"

// CppUTest last: its leak-detection macros redefine new.
#include <CppUTest/TestHarness.h>

using namespace auv;
using namespace auv::sim;

namespace {

constexpr double kLoad = 0.2;
constexpr std::uint32_t kBitrate = 500'000;
constexpr double kSteadyFromS = 120.0;

Scenario paper_spiral(double current_mps) {
  ScenarioResult loaded = load_scenario("paper-spiral", AUV_SCENARIO_DIR);
  CHECK_TRUE(loaded.ok);
  loaded.scenario.current.speed_mps = current_mps;
  loaded.scenario.current.direction_rad = std::numbers::pi / 2.0;
  return loaded.scenario;
}

struct Flight {
  MissionResult result;
  ErrorMetrics steady;
  ErrorMetrics whole;
  std::string log;
};

Flight fly(hal::CanBus& bus, const Scenario& s) {
  MetricsAccumulator steady(kSteadyFromS);
  MetricsAccumulator whole(0.0);
  std::ostringstream log;
  Flight f;
  hal::RamFreshnessStore freshness;
  f.result = run_mission_on(bus, true, {auv::test::test_bus_key(), freshness}, s, MissionOptions{},
                            [&](const MissionTick& t) {
                              steady.add(t);
                              whole.add(t);
                              write_log_row(log, t);
                            });
  f.steady = steady.result();
  f.whole = whole.result();
  f.log = log.str();
  return f;
}

/// |a - b| within 5 % of the clean value b (values within 1e-9 of each other pass).
void within_five_percent(const char* what, double a, double b) {
  const bool ok = std::fabs(a - b) <= 0.05 * std::fabs(b) + 1e-9;
  if (!ok) {
    std::printf("%s: %.9g under garbage, %.9g clean\n", what, a, b);
  }
  CHECK_TRUE(ok);
}

void metrics_within_five_percent(const ErrorMetrics& a, const ErrorMetrics& b) {
  LONGS_EQUAL(b.samples, a.samples);
  within_five_percent("cross-track RMS", a.cross_track_rms_m, b.cross_track_rms_m);
  within_five_percent("cross-track max", a.cross_track_max_m, b.cross_track_max_m);
  within_five_percent("depth RMS", a.depth_rms_m, b.depth_rms_m);
  within_five_percent("depth max", a.depth_max_m, b.depth_max_m);
  within_five_percent("speed RMS", a.speed_rms_mps, b.speed_rms_mps);
  within_five_percent("speed max", a.speed_max_mps, b.speed_max_mps);
  within_five_percent("rudder saturated", a.rudder_saturated_fraction, b.rudder_saturated_fraction);
  within_five_percent("stern saturated", a.stern_saturated_fraction, b.stern_saturated_fraction);
}

/// Flies the scenario clean and under garbage (seed), compares, and reports.
void clean_and_under_garbage(const Scenario& s, std::uint64_t seed, bool completes,
                             StrangerBus::Timing timing = StrangerBus::Timing::kSpread) {
  InProcessFirmware clean_fw(CoreKind::kFloat, auv::test::kTestBusKeyBytes);
  const Flight clean = fly(clean_fw, s);
  STRCMP_EQUAL("", clean.result.error.c_str());
  CHECK_EQUAL(completes, clean.result.completed);

  InProcessFirmware fw(CoreKind::kFloat, auv::test::kTestBusKeyBytes);
  GarbageStranger garbage(GarbageSource(seed), kLoad, kBitrate);
  StrangerBus bus(fw, garbage, timing);
  const Flight dirty = fly(bus, s);
  STRCMP_EQUAL("", dirty.result.error.c_str());
  CHECK_EQUAL(completes, dirty.result.completed);
  LONGS_EQUAL(clean.result.ticks, dirty.result.ticks);
  DOUBLES_EQUAL(clean.result.end_time_s, dirty.result.end_time_s, 1e-9);
  LONGS_EQUAL(0, dirty.result.failsafe_entries);
  metrics_within_five_percent(dirty.steady, clean.steady);
  metrics_within_five_percent(dirty.whole, clean.whole);
  CHECK_TRUE(dirty.log == clean.log);  // nothing of the garbage was acted on

  // The garbage was there, at the load asked for, and reached both receivers.
  const StrangerBus::Stats& g = bus.stats();
  const double bits_per_tick = static_cast<double>(g.bits) / static_cast<double>(g.ticks);
  CHECK(bits_per_tick >= kLoad * kBitrate * 0.1);
  CHECK(bits_per_tick <= kLoad * kBitrate * 0.1 + 135.0);  // at most one frame more
  const protocol::RxCounters& rx = fw.node().rx_counters();
  CHECK(rx.wrong_dlc > 0 && rx.bad_crc > 0 && rx.out_of_range > 0);
  // Every id the node's filters pass is in the table (since NAV_ORIGIN took 0x117): the
  // unknown ids of the garbage never reach the node.
  LONGS_EQUAL(0, rx.unknown_id);
  CHECK(rx.unsealed > 0 && rx.bad_seal > 0 && rx.repeated_counter > 0);
  CHECK(g.to_simulator > 0);
  // The node's telemetry says the same (NODE_RX_*: 16-bit counts once a second, summed as
  // differences by the simulator), up to the last second, also past 65,536.
  const NodeRxTotals& told = dirty.result.node_rx;
  CHECK(told.reports >= dirty.result.ticks / 10 - 1);
  const auto lags_by_at_most_a_second = [](std::uint64_t node, std::uint64_t telemetry) {
    return telemetry <= node && node - telemetry <= 2000;
  };
  CHECK_TRUE(lags_by_at_most_a_second(rx.wrong_dlc, told.wrong_dlc));
  CHECK_TRUE(lags_by_at_most_a_second(rx.bad_crc, told.bad_crc));
  CHECK_TRUE(lags_by_at_most_a_second(rx.unsealed, told.unsealed));
  CHECK_TRUE(lags_by_at_most_a_second(rx.bad_seal, told.bad_seal));
  CHECK_TRUE(lags_by_at_most_a_second(rx.accepted, told.accepted));
  std::printf("\n  telemetry: %d reports, unsealed %llu of the node's %u, wrong dlc %llu of %u",
              told.reports, static_cast<unsigned long long>(told.unsealed), rx.unsealed,
              static_cast<unsigned long long>(told.wrong_dlc), rx.wrong_dlc);
  std::printf(
      "\n  garbage (seed %llu): %.1f frames, %.0f bits per tick = %.2f %% of %u bit/s; "
      "%llu to the simulator's filters of %llu\n  node rx: accepted %u, unknown id %u, wrong "
      "dlc %u, bad crc %u, out of range %u, repeated %u, skipped %u, unsealed %u, bad seal %u\n"
      "  cross-track RMS %.6f m (clean %.6f), depth RMS %.6f m (clean %.6f), speed RMS %.6f "
      "m/s (clean %.6f), t >= %.0f s\n",
      static_cast<unsigned long long>(seed),
      static_cast<double>(g.frames) / static_cast<double>(g.ticks), bits_per_tick,
      100.0 * bits_per_tick / (kBitrate * 0.1), kBitrate,
      static_cast<unsigned long long>(g.to_simulator), static_cast<unsigned long long>(g.frames),
      rx.accepted, rx.unknown_id, rx.wrong_dlc, rx.bad_crc, rx.out_of_range, rx.repeated_counter,
      rx.skipped_counter, rx.unsealed, rx.bad_seal, dirty.steady.cross_track_rms_m,
      clean.steady.cross_track_rms_m, dirty.steady.depth_rms_m, clean.steady.depth_rms_m,
      dirty.steady.speed_rms_mps, clean.steady.speed_rms_mps, kSteadyFromS);
}

}  // namespace

TEST_GROUP(MissionUnderGarbage){};

TEST(MissionUnderGarbage, TheGarbageIsWhatTheIssueSays) {
  // 20 % of 500 kbit/s over 100 ms: 10 000 bits per tick, in frames of 47..111 bits plus
  // their stuff bits.
  GarbageSource source(1);
  double bits = 0.0;
  int forged = 0;
  const int ticks = 50;
  std::size_t frames = 0;
  for (int t = 0; t < ticks; ++t) {
    for (const protocol::CanFrame& f : garbage_for_one_tick(source, kLoad, kBitrate)) {
      bits += frame_bits_on_wire(f);
      ++frames;
      forged += protocol::verify(f) == protocol::RxStatus::kOk ? 1 : 0;
    }
  }
  const double per_tick = bits / ticks;
  CHECK(per_tick >= 10'000.0 && per_tick < 10'135.0);
  const double frames_per_tick = static_cast<double>(frames) / ticks;
  CHECK(frames_per_tick > 100.0 && frames_per_tick < 130.0);
  // About 30 % pass every check a single frame can pass.
  const double forged_share = static_cast<double>(forged) / static_cast<double>(frames);
  CHECK(forged_share > 0.25 && forged_share < 0.35);
  std::printf("\n  %.1f garbage frames per tick (%.1f bits each), %.0f %% forged\n",
              frames_per_tick, bits / static_cast<double>(frames), 100.0 * forged_share);
}

TEST(MissionUnderGarbage, ThePaperMissionFliesAsCleanAtTwentyPercentOfTheBus) {
  clean_and_under_garbage(paper_spiral(0.0), 13, true);
}

TEST(MissionUnderGarbage, AllOfATicksGarbageAtOnceBetweenSyncAndItsSeal) {
  Scenario s = paper_spiral(0.0);
  s.duration_s = 150.0;
  clean_and_under_garbage(s, 7, false, StrangerBus::Timing::kBurst);
}

TEST(MissionUnderGarbage, WithCurrentAndAnotherSeed) {
  Scenario s = paper_spiral(0.25);
  s.duration_s = 150.0;
  clean_and_under_garbage(s, 2026, false);
}

TEST(MissionUnderGarbage, TelemetryCountsAddUpPastTheirSixteenBits) {
  NodeRxTotals totals;
  protocol::RxReport report{};
  report.content.unsealed = 65000;
  report.sequence.accepted = 12;
  totals.add(report);
  report.content.unsealed = 500;  // 1,036 more: the count wrapped between two reports
  report.sequence.accepted = 20;
  totals.add(report);
  report.content.unsealed = 500;  // nothing new
  totals.add(report);
  LONGS_EQUAL(3, totals.reports);
  LONGS_EQUAL(66036, totals.unsealed);
  LONGS_EQUAL(20, totals.accepted);
  LONGS_EQUAL(0, totals.bad_seal);
}
