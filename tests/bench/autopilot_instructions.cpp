// Instruction count of the autopilot step, for callgrind (callgrind_autopilot.sh): start-up
// and 200 warm-up steps outside, then kSteps steps of the recorded paper mission inside
// measured_steps(), the only function callgrind collects (--toggle-collect).
#include <cstdio>
#include <string_view>

#include "firmware/core/autopilot/autopilot.hpp"
#include "firmware/core/guidance/paper_mission.hpp"
#include "tests/bench/autopilot_log.hpp"

namespace {

constexpr std::size_t kWarmUp = 200;
constexpr std::size_t kSteps = 3000;

volatile float g_sink = 0.0f;

[[gnu::noinline]] void measured_steps(auv::core::Autopilot& autopilot,
                                      const std::vector<auv::core::NavSample>& samples) {
  float sink = 0.0f;
  for (std::size_t k = 0; k < kSteps; ++k) {
    sink += autopilot.step(samples[kWarmUp + k]).command.rudder_rad;
  }
  g_sink = sink;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace auv;
  const bool baseline = argc > 1 && std::string_view(argv[1]) == "baseline";
  const std::vector<core::NavSample> samples = bench::load_paper_log();
  if (samples.size() < kWarmUp + kSteps) {
    std::fprintf(stderr, "error: the log has %zu samples, %zu needed\n", samples.size(),
                 kWarmUp + kSteps);
    return 1;
  }
  core::Autopilot autopilot;
  const core::guidance::SegmentResult spiral = core::guidance::make_paper_spiral();
  const auto kind = baseline ? core::ControllerKind::kBaseline : core::ControllerKind::kAdaptive;
  if (autopilot.configure(core::AutopilotConfig::make(kind, core::GainPreset::kTuned)) !=
          core::AutopilotError::kOk ||
      autopilot.set_path({&spiral.segment, 1}) != core::AutopilotError::kOk) {
    return 1;
  }
  for (std::size_t k = 0; k < kWarmUp; ++k) {
    (void)autopilot.step(samples[k]);
  }
  measured_steps(autopilot, samples);
  std::printf("%zu steps measured (%s)\n", kSteps, baseline ? "baseline" : "adaptive");
  return 0;
}
