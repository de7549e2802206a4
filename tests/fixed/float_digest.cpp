// Bit-exact digest of the float core: the recorded paper mission's NavSamples through the
// autopilot (adaptive tuned, adaptive paper, baseline), every bit of every command and
// telemetry value hashed (FNV-1a 64). The fixed-point work must not change the float
// build by one bit: the digest before and after must be equal (docs/fixed-point.md).
//
//   float_digest <nav log>   prints one line per configuration and a total
#include <bit>
#include <cstdint>
#include <cstdio>
#include <vector>

#include "firmware/core/autopilot/autopilot.hpp"
#include "firmware/core/guidance/paper_mission.hpp"
#include "tests/fixed/nav_log.hpp"

namespace {

using namespace auv;

struct Fnv {
  std::uint64_t h = 14695981039346656037ull;
  void byte(std::uint8_t b) {
    h ^= b;
    h *= 1099511628211ull;
  }
  void u32(std::uint32_t v) {
    for (int i = 0; i < 4; ++i) {
      byte(static_cast<std::uint8_t>(v >> (8 * i)));
    }
  }
  void real(float v) { u32(std::bit_cast<std::uint32_t>(v)); }
  void flag(bool v) { byte(v ? 1 : 0); }
};

void hash_output(Fnv& f, const core::AutopilotOutput& o) {
  const core::ActuatorCommand& c = o.command;
  for (const float v : {c.rpm_port, c.rpm_stbd, c.rudder_rad, c.stern_rad}) {
    f.real(v);
  }
  const core::AutopilotTelemetry& t = o.telemetry;
  for (const float v : {t.cross_track_m,      t.vertical_track_m,
                        t.speed_error_mps,    t.heading_error_rad,
                        t.course_desired_rad, t.heading_desired_rad,
                        t.heading_ref_rad,    t.heading_rate_ref_rps,
                        t.depth_desired_m,    t.depth_rate_desired_mps,
                        t.surge_ref_mps,      t.crab_rad,
                        t.progress_m,         t.thrust_n,
                        t.speed_weight_norm,  t.diving_w1_norm,
                        t.diving_w2_norm,     t.steering_weight_norm,
                        t.steering_b_hat,     t.pitch_command_rad}) {
    f.real(v);
  }
  for (const bool v : {t.rudder_saturated, t.stern_saturated, t.thrust_saturated, t.complete}) {
    f.flag(v);
  }
  f.byte(t.segment_index);
  f.byte(static_cast<std::uint8_t>(o.status));
}

std::uint64_t digest(const std::vector<core::NavSample>& samples, core::ControllerKind kind,
                     core::GainPreset preset) {
  core::Autopilot autopilot;
  const core::guidance::SegmentResult spiral = core::guidance::make_paper_spiral();
  if (autopilot.configure(core::AutopilotConfig::make(kind, preset)) != core::AutopilotError::kOk ||
      autopilot.set_path({&spiral.segment, 1}) != core::AutopilotError::kOk) {
    return 0;
  }
  Fnv f;
  for (const core::NavSample& s : samples) {
    hash_output(f, autopilot.step(s));
  }
  return f.h;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: float_digest <nav log>\n");
    return 2;
  }
  const std::vector<core::NavSample> samples = tests::load_nav_log(argv[1]);
  if (samples.empty()) {
    std::fprintf(stderr, "error: no samples in %s\n", argv[1]);
    return 2;
  }
  struct Case {
    const char* name;
    core::ControllerKind kind;
    core::GainPreset preset;
  };
  const Case cases[] = {
      {"adaptive-tuned", core::ControllerKind::kAdaptive, core::GainPreset::kTuned},
      {"adaptive-paper", core::ControllerKind::kAdaptive, core::GainPreset::kPaper},
      {"baseline", core::ControllerKind::kBaseline, core::GainPreset::kTuned}};
  Fnv total;
  for (const Case& c : cases) {
    const std::uint64_t d = digest(samples, c.kind, c.preset);
    std::printf("%-16s %016llx\n", c.name, static_cast<unsigned long long>(d));
    total.u32(static_cast<std::uint32_t>(d));
    total.u32(static_cast<std::uint32_t>(d >> 32));
  }
  std::printf("%-16s %016llx (%zu samples)\n", "total", static_cast<unsigned long long>(total.h),
              samples.size());
  return 0;
}
