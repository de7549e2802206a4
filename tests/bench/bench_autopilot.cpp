// Autopilot step time: one 10 Hz step (guidance + the three laws + command shaping) fed
// the recorded paper mission, per controller configuration. No target on time (benchmarks
// never gate); the instruction count per step is measured by callgrind_autopilot.sh.
#include <benchmark/benchmark.h>

#include "firmware/core/autopilot/autopilot.hpp"
#include "firmware/core/guidance/paper_mission.hpp"
#include "tests/bench/autopilot_log.hpp"

namespace {

using namespace auv;

void BM_AutopilotStep(benchmark::State& state) {
  const auto kind = static_cast<core::ControllerKind>(state.range(0));
  const std::vector<core::NavSample> samples = bench::load_paper_log();
  core::Autopilot autopilot;
  const core::guidance::SegmentResult spiral = core::guidance::make_paper_spiral();
  if (samples.empty() ||
      autopilot.configure(core::AutopilotConfig::make(kind, core::GainPreset::kTuned)) !=
          core::AutopilotError::kOk ||
      autopilot.set_path({&spiral.segment, 1}) != core::AutopilotError::kOk) {
    state.SkipWithError("no log or start-up refused");
    return;
  }
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(autopilot.step(samples[i]));
    if (++i == samples.size()) {
      i = 0;
      autopilot.reset();
    }
  }
  state.SetLabel(kind == core::ControllerKind::kAdaptive ? "adaptive/tuned" : "baseline/tuned");
}
BENCHMARK(BM_AutopilotStep)->Arg(0)->Arg(1);

}  // namespace
