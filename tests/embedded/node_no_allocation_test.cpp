// No allocation in the node after start-up (this source is built twice: the float node, and
// the node's fixed-point build, node_fx_no_allocation_test): with operator new / delete and the
// malloc family counting (counting_allocator.cpp), 10,000 lockstep node ticks on the loopback bus
// (six NAV frames and SYNC in, every tick's ACT, telemetry and status out), fed the recorded paper
// mission over and over, must allocate nothing. Boot and the RUN command are start-up. A plain
// executable (CppUTest's leak detector replaces operator new).
//
//   node_no_allocation_test <nav.bin>
#include <cstdio>
#include <vector>

#include "firmware/node/node.hpp"
#include "tests/bench/autopilot_log.hpp"
#include "tests/embedded/counting_allocator.hpp"
#include "tests/embedded/node_harness.hpp"

namespace {

constexpr int kTicks = 10'000;

#if defined(AUV_CORE_FIXED)
constexpr const char* kNodeName = "node, fixed-point build, adaptive/tuned";
#else
constexpr const char* kNodeName = "node, adaptive/tuned";
#endif

bool run(const char* name, const auv::node::NodeParameters& parameters,
         const std::vector<auv::core::NavSample>& samples) {
  static auv::test::NodeHarness harness;  // static: 28 KiB, and built once
  if (!harness.start(parameters)) {
    std::printf("FAIL %s: the node did not boot into RUN\n", name);
    return false;
  }
  auv::test::reset_allocation_counts();
  float checksum = 0.0f;  // the wire's floats, in either build
  for (int k = 0; k < kTicks; ++k) {
    checksum += harness.tick(samples[static_cast<std::size_t>(k) % samples.size()]).rudder_rad;
  }
  const auv::test::AllocationCounts n = auv::test::allocation_counts();
  const bool running = harness.node().mode() == auv::protocol::NodeMode::Run;
  const bool ok = n.total() == 0 && running;
  std::printf(
      "%s %s: %d node ticks: new %zu, delete %zu, malloc %zu, free %zu (mode %s; "
      "checksum %.4f)\n",
      ok ? "ok  " : "FAIL", name, kTicks, n.news, n.deletes, n.mallocs, n.frees,
      running ? "RUN" : "NOT RUN", static_cast<double>(checksum));
  return ok;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: node_no_allocation_test <nav.bin>\n");
    return 2;
  }
  const std::vector<auv::core::NavSample> samples = auv::bench::load_nav_log(argv[1]);
  if (samples.empty()) {
    std::fprintf(stderr, "error: %s is not a NavSample log\n", argv[1]);
    return 1;
  }
  const auv::node::NodeParameters adaptive;
  bool ok = auv::test::allocation_hooks_are_live();
  ok = run(kNodeName, adaptive, samples) && ok;
  std::printf("%s\n", ok ? "no allocation in the node after start-up" : "NODE ALLOCATES");
  return ok ? 0 : 1;
}
