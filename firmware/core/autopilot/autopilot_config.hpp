// Configuration of the autopilot step: which controllers, their gains, guidance and the
// command limits, with the presets the product ships.
#pragma once

#include <cstdint>

#include "firmware/core/autopilot/autopilot_setup.hpp"
#include "firmware/core/autopilot/command_shaper.hpp"
#include "firmware/core/control/baseline_depth.hpp"
#include "firmware/core/control/baseline_heading.hpp"
#include "firmware/core/control/baseline_speed.hpp"
#include "firmware/core/control/diving_controller.hpp"
#include "firmware/core/control/propeller_map.hpp"
#include "firmware/core/control/speed_controller.hpp"
#include "firmware/core/control/steering_controller.hpp"
#include "firmware/core/guidance/guidance.hpp"
#include "firmware/core/guidance/guidance_defaults.hpp"
#include "firmware/core/real.hpp"

namespace auv::core::inline AUV_CORE_VARIANT {

struct AutopilotConfig {
  ControllerKind controller = ControllerKind::kAdaptive;
  Real period_s = R(0.1);       ///< T, the control period
  Real surge_ref_mps = R(1.8);  ///< u_d through the water
  guidance::GuidanceConfig guidance{};
  control::SpeedControllerConfig speed{};
  control::DivingControllerConfig diving{};
  control::SteeringControllerConfig steering{};
  control::BaselineSpeedConfig baseline_speed{};
  control::BaselineDepthConfig baseline_depth{};
  control::BaselineHeadingConfig baseline_heading{};
  control::PropellerMapConfig propellers{};
  CommandLimits limits{};

  /// A complete configuration for the NPS AUV II with the raised propeller limit.
  static AutopilotConfig make(ControllerKind controller, GainPreset preset);

  /// Uses `map` for the propellers and derives every limit that depends on it: the rpm
  /// limit of the shaper and the thrust limits of both speed laws (+-all propellers at
  /// their limit), so that a law saturates, and freezes its adaptation, where the
  /// propellers do.
  void use_propellers(const control::PropellerMapConfig& map);

  /// Sets the control period T and what the presets define in periods of T: the diving
  /// law's command filters, tau = 2 T (PAPER_NOTES section 3: tau >= 2 T). The presets are
  /// made for the node's 10 Hz (T = 0.1 s, tau = 0.2 s); a core stepped at another rate
  /// calls this after make().
  void use_period(Real control_period_s);
};

/// The preset of the setup's controller and gains with its overrides applied.
[[nodiscard]] AutopilotConfig make_autopilot_config(const AutopilotSetup& setup);

}  // namespace auv::core::inline AUV_CORE_VARIANT
