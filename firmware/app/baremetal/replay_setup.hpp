// The autopilot the replay runs, on the target and on the host alike: the adaptive
// controllers with the tuned gains on the paper spiral, as `auv-sim mission --scenario
// paper-spiral` flies them (host_sim/scenarios/paper-spiral.toml: 1.8 m/s, lookahead
// factor 2, LOS without integral action, the raised propeller limit).
#pragma once

#include "firmware/core/autopilot/autopilot.hpp"
#include "firmware/core/guidance/paper_mission.hpp"

namespace auv::baremetal {

[[nodiscard]] inline core::AutopilotConfig replay_config() {
  core::AutopilotConfig c =
      core::AutopilotConfig::make(core::ControllerKind::kAdaptive, core::GainPreset::kTuned);
  c.surge_ref_mps = core::guidance::kPaperSurgeSpeed_mps;
  c.guidance.los.lookahead_factor = core::R(2);
  c.guidance.los.integral_enabled = false;
  return c;
}

/// Configures `autopilot` for the replay; false when it refuses (a programming error).
[[nodiscard]] inline bool setup_replay(core::Autopilot& autopilot) {
  if (autopilot.configure(replay_config()) != core::AutopilotError::kOk) {
    return false;
  }
  const core::guidance::SegmentResult spiral = core::guidance::make_paper_spiral();
  if (spiral.error != core::guidance::PathError::kOk) {
    return false;
  }
  return autopilot.set_path({&spiral.segment, 1}) == core::AutopilotError::kOk;
}

}  // namespace auv::baremetal
