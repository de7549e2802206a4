// Instruction counts of the survey range's node-side work, for callgrind
// (callgrind_window.sh): each measured_* function runs kRounds of one job and is the only
// thing callgrind collects in its run. The jobs, on a 64-segment staircase mission of 150 m
// legs with 20 m corners rounded (the largest mission the wire carries):
//   check    the node's check of the whole mission (mission_check.hpp), as in handle() when
//            it is uploaded, in RUN too
//   window   a window started at the mission's first piece and moved on once (two builds)
//   set      the core's guidance taking that window (check and rounding: what
//            continue_path does besides the tracker's rebase)
#include <cstdio>
#include <string_view>
#include <vector>

#include "firmware/core/guidance/guidance.hpp"
#include "firmware/node/mission_check.hpp"
#include "firmware/node/mission_window.hpp"

namespace {

namespace m = auv::protocol::mission;
namespace g = auv::core::guidance;
using auv::node::MissionWindow;

constexpr int kRounds = 200;
volatile unsigned g_sink = 0;

m::WireMission staircase() {
  m::WireMission w;
  w.id = 1;
  w.speed_mmps = 1800;
  w.max_depth_cm = 5000;
  std::int32_t n = 0, e = 0;
  for (int i = 0; i < 64; ++i) {
    m::WireSegment& s = w.segments[w.count++];
    s.north0_cm = n, s.east0_cm = e, s.down0_cm = s.down1_cm = 1000;
    (i % 2 == 0 ? n : e) += 15000;
    s.north1_cm = n, s.east1_cm = e;
  }
  return w;
}

[[gnu::noinline]] void measured_check(const m::WireMission& mission,
                                      const auv::node::MissionLimits& limits) {
  for (int k = 0; k < kRounds; ++k) {
    g_sink = g_sink + static_cast<unsigned>(auv::node::check_mission(mission, limits).result);
  }
}

[[gnu::noinline]] void measured_window(MissionWindow& window, const m::WireMission& mission) {
  for (int k = 0; k < kRounds; ++k) {
    (void)window.start(mission.active(), 20.0f, auv::node::GridOrigin{});
    // Moves on once: to the first leg's second piece (a cut: the core's segment 1).
    g_sink = g_sink + (window.move_on(1) ? 1u : 0u);
  }
}

[[gnu::noinline]] void measured_set(g::Guidance& guidance, const MissionWindow& window) {
  for (int k = 0; k < kRounds; ++k) {
    g_sink = g_sink + static_cast<unsigned>(guidance.set_path(window.pieces()));
  }
}

}  // namespace

int main(int argc, char** argv) {
  const std::string_view job = argc > 1 ? argv[1] : "";
  const m::WireMission mission = staircase();
  auv::node::MissionLimits limits;
  limits.corner_radius_m = 20.0f;
  MissionWindow window;
  if (job == "check") {
    measured_check(mission, limits);
  } else if (job == "window") {
    measured_window(window, mission);
  } else if (job == "set") {
    (void)window.start(mission.active(), 20.0f, auv::node::GridOrigin{});
    g::GuidanceConfig config;
    config.corner_radius_m = 20.0f;
    g::Guidance guidance;
    (void)guidance.configure(config);
    measured_set(guidance, window);
  } else {
    std::fprintf(stderr, "usage: window_instructions check|window|set\n");
    return 2;
  }
  std::printf("%u\n", g_sink);
  return 0;
}
