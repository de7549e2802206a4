// Node tick time: one lockstep tick on the loopback bus (six NAV frames and SYNC decoded
// and checked, the autopilot step, ACT + telemetry + status encoded and sent, the bench
// side reading them back), fed the recorded paper mission. No target on time.
#include <benchmark/benchmark.h>

#include "tests/bench/autopilot_log.hpp"
#include "tests/embedded/node_harness.hpp"

namespace {

void BM_NodeTick(benchmark::State& state) {
  const std::vector<auv::core::NavSample> samples = auv::bench::load_paper_log();
  static auv::test::NodeHarness harness;
  if (samples.empty() || !harness.start(auv::node::NodeParameters{})) {
    state.SkipWithError("no log, or the node did not reach RUN");
    return;
  }
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(harness.tick(samples[i]));
    i = (i + 1) % samples.size();
  }
  state.SetLabel("adaptive/tuned, loopback, lockstep");
}
BENCHMARK(BM_NodeTick);

}  // namespace
