// AutopilotTelemetry <-> TLM_* messages.
#include "firmware/node/telemetry_frames.hpp"

namespace auv::node::inline AUV_CORE_VARIANT {

TelemetryFrames telemetry_frames(const core::AutopilotTelemetry& t) {
  TelemetryFrames f{};
  f.tracking.cross_track_m = t.cross_track_m;
  f.tracking.vertical_track_m = t.vertical_track_m;
  f.tracking.speed_error_mps = t.speed_error_mps;
  f.adaptive.speed_weight_norm = t.speed_weight_norm;
  f.adaptive.diving_w1_norm = t.diving_w1_norm;
  f.adaptive.diving_w2_norm = t.diving_w2_norm;
  f.steering.b_hat = t.steering_b_hat;
  f.steering.steering_weight_norm = t.steering_weight_norm;
  f.guidance.progress_m = t.progress_m;
  f.guidance.depth_desired_m = t.depth_desired_m;
  f.guidance.complete = t.complete;
  f.heading.course_desired_rad = t.course_desired_rad;
  f.heading.heading_desired_rad = t.heading_desired_rad;
  f.heading.heading_ref_rad = t.heading_ref_rad;
  f.control.thrust_n = t.thrust_n;
  f.control.pitch_command_rad = t.pitch_command_rad;
  f.control.surge_ref_mps = t.surge_ref_mps;
  f.control.port_saturated = t.thrust_saturated;
  f.control.starboard_saturated = t.thrust_saturated;
  f.control.rudder_saturated = t.rudder_saturated;
  f.control.stern_plane_saturated = t.stern_saturated;
  return f;
}

void apply(const protocol::TlmTracking& m, core::AutopilotTelemetry& t) {
  t.cross_track_m = m.cross_track_m;
  t.vertical_track_m = m.vertical_track_m;
  t.speed_error_mps = m.speed_error_mps;
}

void apply(const protocol::TlmAdaptive& m, core::AutopilotTelemetry& t) {
  t.speed_weight_norm = m.speed_weight_norm;
  t.diving_w1_norm = m.diving_w1_norm;
  t.diving_w2_norm = m.diving_w2_norm;
}

void apply(const protocol::TlmSteering& m, core::AutopilotTelemetry& t) {
  t.steering_b_hat = m.b_hat;
  t.steering_weight_norm = m.steering_weight_norm;
}

void apply(const protocol::TlmGuidance& m, core::AutopilotTelemetry& t) {
  t.progress_m = m.progress_m;
  t.depth_desired_m = m.depth_desired_m;
  t.complete = m.complete;
}

void apply(const protocol::TlmHeading& m, core::AutopilotTelemetry& t) {
  t.course_desired_rad = m.course_desired_rad;
  t.heading_desired_rad = m.heading_desired_rad;
  t.heading_ref_rad = m.heading_ref_rad;
}

void apply(const protocol::TlmControl& m, core::AutopilotTelemetry& t) {
  t.thrust_n = m.thrust_n;
  t.pitch_command_rad = m.pitch_command_rad;
  t.surge_ref_mps = m.surge_ref_mps;
  t.thrust_saturated = m.port_saturated || m.starboard_saturated;
  t.rudder_saturated = m.rudder_saturated;
  t.stern_saturated = m.stern_plane_saturated;
}

}  // namespace auv::node::inline AUV_CORE_VARIANT
