// The fixed-point core with the float autopilot's interface, for float programs (the
// simulator, the tests): NavSample in, AutopilotOutput out, both the float structs, the
// conversion at the boundary (boundary.hpp: each value rounded to its Q format, saturated;
// back to the nearest float). Include from code compiled for float only.
//
// Configured from an AutopilotSetup (the preset and the mission's choices), which both
// builds turn into their configuration with the same make_autopilot_config.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

#include "firmware/core/autopilot/autopilot.hpp"
#include "firmware/core/autopilot/autopilot_config.hpp"
#include "firmware/core/fixed/fixed_core_bridge.hpp"

#if defined(AUV_CORE_FIXED)
#error "fixed_core_autopilot.hpp is the float-side wrapper: include it from float code"
#endif

namespace auv::core::inline AUV_CORE_VARIANT {

class FixedCoreAutopilot {
 public:
  FixedCoreAutopilot();
  FixedCoreAutopilot(const FixedCoreAutopilot&) = delete;
  FixedCoreAutopilot& operator=(const FixedCoreAutopilot&) = delete;

  /// configure(make_autopilot_config(setup)) on the fixed-point core.
  AutopilotError configure(const AutopilotSetup& setup);
  AutopilotError set_path(std::span<const guidance::PathSegment> segments);
  /// Autopilot::continue_path and shift_origin, on the fixed-point core.
  AutopilotError continue_path(std::span<const guidance::PathSegment> segments,
                               Real& dropped_progress_m);
  void shift_origin(std::int32_t north_m, std::int32_t east_m);
  /// Autopilot::switch_path, check_path and set_surge_ref, on the fixed-point core.
  AutopilotError switch_path(std::span<const guidance::PathSegment> segments);
  [[nodiscard]] AutopilotError check_path(std::span<const guidance::PathSegment> segments) const;
  AutopilotError set_surge_ref(Real surge_ref_mps);
  /// The guidance's segment index of its last output (Autopilot::guidance_segment_index).
  [[nodiscard]] std::size_t guidance_segment_index() const;
  /// One control period. A NavSample with a value that is not finite is passed on as
  /// invalid (the fixed-point core has no NaN): the command is held, as the float core does.
  AutopilotOutput step(const NavSample& nav);
  void reset();
  /// Autopilot::reset(current): the laws restart from the command the actuators hold.
  void reset(const ActuatorCommand& current);
  [[nodiscard]] bool ready() const;

 private:
  boundary::FixedAutopilotStorage storage_;
};

}  // namespace auv::core::inline AUV_CORE_VARIANT
