// The fixed-point core replay, shared by the Cortex-M3 image (semihosting) and its host twin
// (fixed_replay_host.cpp): the recorded paper mission's NavSamples (the float32 log of
// firmware/app/baremetal/nav_record.hpp), converted to Q15.16 from their bits, through the
// fixed-point autopilot with the adaptive tuned, adaptive paper and baseline controllers; one
// line of raw Q values per tick. Integer arithmetic only, so both print the same bytes.
//
//   line   "<case> <tick> <rpm_port> <rpm_stbd> <rudder> <stern> <status>\n", raw Q15.16
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "firmware/core/autopilot/autopilot.hpp"
#include "firmware/core/fixed/boundary.hpp"
#include "firmware/core/fixed/q_convert.hpp"
#include "firmware/core/guidance/paper_mission.hpp"
#include "tests/fixed/cortex_m3/replay_io.hpp"

#if !defined(AUV_CORE_FIXED)
#error "the fixed-point replay is compiled against the fixed-point core"
#endif

namespace auv::fixed_replay {

inline constexpr int kCases = 3;

/// One record as a fixed-point NavSample: every float converted from its bit pattern.
inline core::NavSample decode(std::span<const std::uint8_t, kRecordBytes> r) {
  core::NavSample s;
  std::size_t at = 0;
  core::boundary::visit_nav(s, [&](core::Real& v) {
    v = core::fixed::from_float_bits<core::Real>(load_u32(r, at));
    at += 4;
  });
  s.valid = (load_u32(r, at) & 1u) != 0;
  return s;
}

/// Configures for case 0 (adaptive tuned), 1 (adaptive paper) or 2 (baseline) on the spiral.
[[nodiscard]] inline bool setup(core::Autopilot& autopilot, int which) {
  core::AutopilotSetup s;
  s.controller = which == 2 ? core::ControllerKind::kBaseline : core::ControllerKind::kAdaptive;
  s.gains = which == 1 ? core::GainPreset::kPaper : core::GainPreset::kTuned;
  if (autopilot.configure(core::make_autopilot_config(s)) != core::AutopilotError::kOk) {
    return false;
  }
  const core::guidance::SegmentResult spiral = core::guidance::make_paper_spiral();
  return spiral.error == core::guidance::PathError::kOk &&
         autopilot.set_path({&spiral.segment, 1}) == core::AutopilotError::kOk;
}

inline void format(Line& line, int which, std::uint32_t tick, const core::AutopilotOutput& out) {
  line.integer(which);
  line.text(" ");
  line.integer(tick);
  for (const core::Real v : {out.command.rpm_port, out.command.rpm_stbd, out.command.rudder_rad,
                             out.command.stern_rad}) {
    line.text(" ");
    line.integer(v.raw());
  }
  line.text(" ");
  line.integer(static_cast<int>(out.status));
  line.text("\n");
}

}  // namespace auv::fixed_replay
