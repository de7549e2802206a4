// What a mission chooses of the autopilot, the rest being the preset (autopilot_config.hpp).
//
// One type for everyone who holds those choices: the node's parameters 0-5, 7 and 8
// (firmware/node/node_parameters.hpp), the simulator's scenario (host_sim/mission) and the
// fixed-point core's boundary (fixed/fixed_core_bridge.hpp). Plain floats and bytes, outside
// variant.hpp's namespaces, so the float and the fixed build see the same type: a float
// program hands it to the fixed-point core as it is, and the fixed build reads the floats
// by their bit patterns (fixed/q_convert.hpp), with no floating point at run time.
#pragma once

#include <cstdint>

#include "firmware/core/guidance/guidance_defaults.hpp"

namespace auv::core {

enum class ControllerKind : std::uint8_t {
  kAdaptive = 0,  ///< the paper's three adaptive RBF controllers
  kBaseline = 1,  ///< PID heading, PID depth through a pitch loop, PI speed
};

enum class GainPreset : std::uint8_t {
  kPaper = 0,  ///< the paper's gains, mapped as PAPER_NOTES says
  kTuned = 1,  ///< ours (docs/autopilot.md gives the reasons)
};

/// The guidance law (node parameter 4, scenario, campaign); guidance::GuidanceLaw.
enum class GuidanceLaw : std::uint8_t {
  kLos = 0,   ///< LOS, the crab angle measured over ground
  kIlos = 1,  ///< integral LOS, the crab angle measured over ground
  kAlos = 2,  ///< adaptive LOS: both crab angles estimated, no velocity over ground
};

struct AutopilotSetup {
  ControllerKind controller = ControllerKind::kAdaptive;
  GainPreset gains = GainPreset::kTuned;
  float surge_ref_mps = 1.8f;     ///< u_d through the water
  float lookahead_factor = 2.0f;  ///< n, Delta = n L
  GuidanceLaw guidance_law = GuidanceLaw::kLos;
  bool stock_propellers = false;  ///< the published 1500 rpm limit instead of 2450
  float corner_radius_m = 0.0f;   ///< GuidanceConfig::corner_radius_m, 0 = corners not rounded
  float turn_preview_s = guidance_defaults::kTurnPreview_s;  ///< GuidanceConfig::turn_preview_s
};

}  // namespace auv::core
