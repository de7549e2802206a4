// auv-nav-record: flies the paper mission on the host (6-DOF plant, the node on the
// in-process loopback bus) and writes the NavSample of every tick, as the node received it
// (wire-quantised), as a binary log (nav_record.hpp) for the replay on the emulated
// Cortex-M4. It then replays the log open-loop through a fresh autopilot configured as the
// target's replay is (replay_setup.hpp) and checks that this gives the commands the node
// sent in RUN to within the ACT_COMMAND resolution (the mission sees them decoded from the
// wire), so the log is known to reproduce the mission.
//
//   auv-nav-record <out.bin> [--current-mps 0.25]
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "firmware/app/baremetal/nav_record.hpp"
#include "firmware/app/baremetal/replay_setup.hpp"
#include "host_sim/mission/mission_runner.hpp"
#include "host_sim/mission/scenario.hpp"

namespace rec = auv::baremetal::nav_record;

int main(int argc, char** argv) {
  if (argc != 2 && !(argc == 4 && std::strcmp(argv[2], "--current-mps") == 0)) {
    std::fprintf(stderr, "usage: auv-nav-record <out.bin> [--current-mps <speed>]\n");
    return 2;
  }
  auv::sim::ScenarioResult loaded = auv::sim::load_scenario("paper-spiral", AUV_SCENARIO_DIR);
  if (!loaded.ok) {
    std::fprintf(stderr, "error: %s\n", loaded.error.c_str());
    return 1;
  }
  if (argc == 4) {
    loaded.scenario.current.speed_mps = std::atof(argv[3]);
  }
  std::vector<auv::core::NavSample> samples;
  std::vector<auv::core::ActuatorCommand> commands;
  std::vector<bool> running;
  const auv::sim::MissionResult result =
      auv::sim::run_mission(loaded.scenario, {}, [&](const auv::sim::MissionTick& tick) {
        samples.push_back(tick.nav);
        commands.push_back(tick.autopilot.command);
        running.push_back(tick.node.mode == auv::protocol::NodeMode::Run);
      });
  if (!result.configured || !result.error.empty()) {
    std::fprintf(stderr, "error: mission failed: %s\n", result.error.c_str());
    return 1;
  }

  std::FILE* out = std::fopen(argv[1], "wb");
  if (out == nullptr) {
    std::fprintf(stderr, "error: cannot write %s\n", argv[1]);
    return 1;
  }
  std::array<std::uint8_t, rec::kHeaderBytes> header{};
  rec::encode_header(static_cast<std::uint32_t>(samples.size()), header);
  bool ok = std::fwrite(header.data(), 1, header.size(), out) == header.size();
  for (const auv::core::NavSample& s : samples) {
    std::array<std::uint8_t, rec::kRecordBytes> record{};
    rec::encode(s, record);
    ok = ok && std::fwrite(record.data(), 1, record.size(), out) == record.size();
  }
  ok = (std::fclose(out) == 0) && ok;
  if (!ok) {
    std::fprintf(stderr, "error: writing %s failed\n", argv[1]);
    return 1;
  }

  auv::core::Autopilot replay;
  if (!auv::baremetal::setup_replay(replay)) {
    std::fprintf(stderr, "error: the replay configuration was refused\n");
    return 1;
  }
  // One ACT_COMMAND step (firmware/protocol/table.hpp): 1 rpm, 2e-4 rad; the decoded
  // value is within half a step of what the node computed.
  constexpr float kRpmStep = 1.0f;
  constexpr float kFinStep = 2e-4f;
  std::size_t compared = 0, differing = 0;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const auv::core::ActuatorCommand c = replay.step(samples[i]).command;
    if (!running[i]) {
      continue;
    }
    const auv::core::ActuatorCommand& m = commands[i];
    ++compared;
    const bool same = std::fabs(c.rpm_port - m.rpm_port) <= kRpmStep &&
                      std::fabs(c.rpm_stbd - m.rpm_stbd) <= kRpmStep &&
                      std::fabs(c.rudder_rad - m.rudder_rad) <= kFinStep &&
                      std::fabs(c.stern_rad - m.stern_rad) <= kFinStep;
    differing += same ? 0 : 1;
  }
  std::printf(
      "%s: %zu samples (%.1f s, completed %s); the open-loop replay gives the node's "
      "commands to one wire step: %s (%zu of %zu RUN ticks differ)\n",
      argv[1], samples.size(), result.end_time_s, result.completed ? "yes" : "no",
      differing == 0 && compared > 0 ? "yes" : "NO", differing, compared);
  return differing == 0 && compared > 0 ? 0 : 1;
}
