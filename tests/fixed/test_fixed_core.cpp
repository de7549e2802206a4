// The fixed-point core against the float core, open loop: the recorded paper mission's
// NavSamples through both (the same inputs every tick), their commands compared. Closed-loop
// results are in tests/mission. Also: the boundary, and both builds in one program.
#include <cmath>
#include <cstdio>
#include <vector>

#include "firmware/core/autopilot/autopilot.hpp"
#include "firmware/core/fixed/fixed_core_autopilot.hpp"
#include "firmware/core/guidance/paper_mission.hpp"
#include "tests/fixed/nav_log.hpp"

// CppUTest last: its leak-detection macros redefine new.
#include <CppUTest/TestHarness.h>

namespace {

using namespace auv::core;

struct Difference {
  double max = 0.0;
  double sum2 = 0.0;
  int n = 0;
  void add(double d) {
    max = std::fmax(max, std::fabs(d));
    sum2 += d * d;
    ++n;
  }
  [[nodiscard]] double rms() const { return n > 0 ? std::sqrt(sum2 / n) : 0.0; }
};

struct Comparison {
  Difference rpm;
  Difference rudder;
  Difference stern;
  int float_complete_at = -1;
  int fixed_complete_at = -1;
};

Comparison compare(ControllerKind kind, GainPreset preset, std::size_t from = 0,
                   std::size_t to = 0) {
  const std::vector<NavSample> samples = auv::tests::load_paper_nav_log();
  AutopilotSetup setup;
  setup.controller = kind;
  setup.gains = preset;
  Autopilot fl;
  FixedCoreAutopilot fx;
  const guidance::SegmentResult spiral = guidance::make_paper_spiral();
  CHECK(fl.configure(make_autopilot_config(setup)) == AutopilotError::kOk);
  CHECK(fx.configure(setup) == AutopilotError::kOk);
  CHECK(fl.set_path({&spiral.segment, 1}) == AutopilotError::kOk);
  CHECK(fx.set_path({&spiral.segment, 1}) == AutopilotError::kOk);
  CHECK(fx.ready());
  Comparison c;  // over [from, to), the whole log by default
  const std::size_t n = to > 0 && to < samples.size() ? to : samples.size();
  for (std::size_t k = 0; k < n; ++k) {
    const AutopilotOutput a = fl.step(samples[k]);
    const AutopilotOutput b = fx.step(samples[k]);
    if (k >= from) {
      c.rpm.add(b.command.rpm_port - a.command.rpm_port);
      c.rudder.add(b.command.rudder_rad - a.command.rudder_rad);
      c.stern.add(b.command.stern_rad - a.command.stern_rad);
    }
    if (c.float_complete_at < 0 && a.status == AutopilotStatus::kComplete) {
      c.float_complete_at = static_cast<int>(k);
    }
    if (c.fixed_complete_at < 0 && b.status == AutopilotStatus::kComplete) {
      c.fixed_complete_at = static_cast<int>(k);
    }
  }
  CHECK(samples.size() > 3000);
  return c;
}

void print(const char* name, const Comparison& c) {
  std::printf(
      "\n  %-15s fixed - float over the log: rpm RMS %.3f max %.3f, rudder RMS %.2e max %.2e rad, "
      "stern RMS %.2e max %.2e rad; complete at tick %d / %d",
      name, c.rpm.rms(), c.rpm.max, c.rudder.rms(), c.rudder.max, c.stern.rms(), c.stern.max,
      c.fixed_complete_at, c.float_complete_at);
}

}  // namespace

TEST_GROUP(FixedCore){};

// Open loop the integrators (PID integrals, network weights, b_hat) integrate the rounding
// differences with no feedback to correct them, so the commands drift apart over minutes;
// in flight the loop closes and the results agree (tests/mission). So the commands are
// compared over 15..60 s: after the start at rest, where u < u_min makes the diving law a
// gain of ~100 rad per rad/s on the pitch rate (both builds chatter there, differently).
TEST(FixedCore, TunedAdaptiveCommandsFollowTheFloatCoreOpenLoop) {
  const Comparison c = compare(ControllerKind::kAdaptive, GainPreset::kTuned, 150, 600);
  print("adaptive tuned", c);
  CHECK(c.rpm.rms() < 1.0);
  CHECK(c.rudder.rms() < 1e-3);
  CHECK(c.stern.rms() < 0.02);
}

TEST(FixedCore, BaselineCommandsFollowTheFloatCoreOpenLoop) {
  const Comparison c = compare(ControllerKind::kBaseline, GainPreset::kTuned, 150, 600);
  print("baseline", c);
  CHECK(c.rpm.rms() < 1.0);
  CHECK(c.rudder.rms() < 1e-3);
  CHECK(c.stern.rms() < 0.01);
}

TEST(FixedCore, EveryControllerCompletesThePathAtTheSameTickOpenLoop) {
  struct Case {
    const char* name;
    ControllerKind kind;
    GainPreset preset;
  };
  for (const Case& k : {Case{"adaptive tuned", ControllerKind::kAdaptive, GainPreset::kTuned},
                        Case{"adaptive paper", ControllerKind::kAdaptive, GainPreset::kPaper},
                        Case{"baseline", ControllerKind::kBaseline, GainPreset::kTuned}}) {
    const Comparison c = compare(k.kind, k.preset);
    print(k.name, c);
    CHECK(c.float_complete_at > 0);
    CHECK(std::abs(c.fixed_complete_at - c.float_complete_at) <= 1);
    CHECK(c.stern.max <= 2.0 * 0.3490659 + 1e-3);  // both within the fin limits
    CHECK(c.rudder.max <= 2.0 * 0.3490659 + 1e-3);
  }
}

TEST(FixedCore, NonFiniteNavigationIsHeldLikeTheFloatCore) {
  const std::vector<NavSample> samples = auv::tests::load_paper_nav_log();
  FixedCoreAutopilot fx;
  const guidance::SegmentResult spiral = guidance::make_paper_spiral();
  CHECK(fx.configure(AutopilotSetup{}) == AutopilotError::kOk);
  CHECK(fx.set_path({&spiral.segment, 1}) == AutopilotError::kOk);
  AutopilotOutput last{};
  for (std::size_t k = 0; k < 500; ++k) {
    last = fx.step(samples[k]);
  }
  NavSample bad = samples[500];
  bad.yaw_rad = std::nanf("");
  const AutopilotOutput held = fx.step(bad);
  CHECK(held.status == AutopilotStatus::kInvalidInput);
  DOUBLES_EQUAL(last.command.rudder_rad, held.command.rudder_rad, 0.0);
  DOUBLES_EQUAL(last.command.rpm_port, held.command.rpm_port, 0.0);
}

TEST(FixedCore, RefusesWhatTheFloatCoreRefuses) {
  FixedCoreAutopilot fx;
  AutopilotSetup setup;
  setup.lookahead_factor = R(9);  // outside [2, 5]
  CHECK(fx.configure(setup) == AutopilotError::kBadGuidance);
  CHECK(fx.set_path({}) == AutopilotError::kNotConfigured);
  CHECK(!fx.ready());
  CHECK(fx.step(NavSample{}).status == AutopilotStatus::kNotReady);
}
