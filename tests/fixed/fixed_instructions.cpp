// Instruction count of the fixed-point autopilot step, for callgrind (callgrind_fixed.sh),
// as tests/bench/autopilot_instructions.cpp counts the float one: the recorded paper mission
// converted to Q15.16 outside, 200 warm-up steps outside, then kSteps steps inside
// measured_steps(), the only function callgrind collects (--toggle-collect).
//
//   fixed_instructions <nav log> [adaptive|baseline]
#include <array>
#include <cstdio>
#include <fstream>
#include <string_view>
#include <vector>

#include "tests/fixed/cortex_m3/fixed_replay.hpp"

namespace {

namespace fr = auv::fixed_replay;
using namespace auv::core;

constexpr std::size_t kWarmUp = 200;
constexpr std::size_t kSteps = 3000;

volatile std::int32_t g_sink = 0;

[[gnu::noinline]] void measured_steps(Autopilot& autopilot, const std::vector<NavSample>& samples) {
  std::int32_t sink = 0;
  for (std::size_t k = 0; k < kSteps; ++k) {
    sink += autopilot.step(samples[kWarmUp + k]).command.rudder_rad.raw();
  }
  g_sink = sink;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: fixed_instructions <nav log> [adaptive|baseline]\n");
    return 2;
  }
  const bool baseline = argc > 2 && std::string_view(argv[2]) == "baseline";
  std::ifstream in(argv[1], std::ios::binary);
  std::array<std::uint8_t, fr::kHeaderBytes> header{};
  if (!in.read(reinterpret_cast<char*>(header.data()), header.size()) ||
      fr::record_count(header) < 0) {
    std::fprintf(stderr, "error: %s is not a NavSample log\n", argv[1]);
    return 2;
  }
  std::vector<NavSample> samples;
  std::array<std::uint8_t, fr::kRecordBytes> record{};
  while (in.read(reinterpret_cast<char*>(record.data()), record.size())) {
    samples.push_back(fr::decode(record));
  }
  if (samples.size() < kWarmUp + kSteps) {
    std::fprintf(stderr, "error: the log has %zu samples, %zu needed\n", samples.size(),
                 kWarmUp + kSteps);
    return 1;
  }
  static Autopilot autopilot;
  const guidance::SegmentResult spiral = guidance::make_paper_spiral();
  const auto kind = baseline ? ControllerKind::kBaseline : ControllerKind::kAdaptive;
  if (autopilot.configure(AutopilotConfig::make(kind, GainPreset::kTuned)) != AutopilotError::kOk ||
      autopilot.set_path({&spiral.segment, 1}) != AutopilotError::kOk) {
    return 1;
  }
  for (std::size_t k = 0; k < kWarmUp; ++k) {
    (void)autopilot.step(samples[k]);
  }
  measured_steps(autopilot, samples);
  std::printf("%zu steps measured (%s, fixed point)\n", kSteps, baseline ? "baseline" : "adaptive");
  return 0;
}
