// Known-bad image: the FLOAT core built for the Cortex-M3, which has no FPU. Every float
// operation of the laws becomes a call into libgcc's soft-float helpers, so the image check
// with FORBID_SOFT_FLOAT must refuse this image (tests m3_*_float_core): the check can fail.
#include "firmware/core/autopilot/autopilot.hpp"
#include "firmware/core/guidance/paper_mission.hpp"

#if defined(AUV_CORE_FIXED)
#error "this image is the float core on purpose"
#endif

namespace {

auv::core::Autopilot autopilot;
volatile float sink = 0.0f;

}  // namespace

extern "C" int auv_app_main() {
  using namespace auv::core;
  const guidance::SegmentResult spiral = guidance::make_paper_spiral();
  if (autopilot.configure(AutopilotConfig::make(ControllerKind::kAdaptive, GainPreset::kTuned)) !=
          AutopilotError::kOk ||
      autopilot.set_path({&spiral.segment, 1}) != AutopilotError::kOk) {
    return 1;
  }
  NavSample nav;
  nav.valid = true;
  nav.east_m = R(35);
  nav.surge_mps = R(1.8);
  for (int k = 0; k < 10; ++k) {
    sink = autopilot.step(nav).command.rudder_rad;
  }
  return 0;
}
