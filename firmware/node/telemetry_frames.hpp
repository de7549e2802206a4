// The autopilot's telemetry as the six TLM frames, and back: the node encodes with
// telemetry_frames(), the bench decodes with apply(), so both read the wire the same way.
//
// The frames carry every telemetry field the bench logs; apply() leaves the rest
// (heading error, reference rates, crab, segment) untouched. Port and starboard
// saturation are both the speed law's thrust_saturated.
#pragma once

#include "firmware/core/autopilot/autopilot.hpp"
#include "firmware/core/variant.hpp"
#include "firmware/protocol/messages.hpp"

namespace auv::node::inline AUV_CORE_VARIANT {

struct TelemetryFrames {
  protocol::TlmTracking tracking;
  protocol::TlmAdaptive adaptive;
  protocol::TlmSteering steering;
  protocol::TlmGuidance guidance;
  protocol::TlmHeading heading;
  protocol::TlmControl control;
};

/// progress_m: the progress along the whole mission (MissionProgress::wire_m), which the
/// fixed build's Real telemetry cannot hold beyond 32 km.
[[nodiscard]] TelemetryFrames telemetry_frames(const core::AutopilotTelemetry& t, float progress_m);

void apply(const protocol::TlmTracking& m, core::AutopilotTelemetry& t);
void apply(const protocol::TlmAdaptive& m, core::AutopilotTelemetry& t);
void apply(const protocol::TlmSteering& m, core::AutopilotTelemetry& t);
void apply(const protocol::TlmGuidance& m, core::AutopilotTelemetry& t);
void apply(const protocol::TlmHeading& m, core::AutopilotTelemetry& t);
void apply(const protocol::TlmControl& m, core::AutopilotTelemetry& t);

}  // namespace auv::node::inline AUV_CORE_VARIANT
