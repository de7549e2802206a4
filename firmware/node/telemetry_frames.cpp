// AutopilotTelemetry <-> TLM_* messages.
#include "firmware/node/telemetry_frames.hpp"

#include "firmware/node/node_real.hpp"

namespace auv::node::inline AUV_CORE_VARIANT {

TelemetryFrames telemetry_frames(const core::AutopilotTelemetry& t, float progress_m) {
  TelemetryFrames f{};
  f.tracking.cross_track_m = float_of(t.cross_track_m);
  f.tracking.vertical_track_m = float_of(t.vertical_track_m);
  f.tracking.speed_error_mps = float_of(t.speed_error_mps);
  f.adaptive.speed_weight_norm = float_of(t.speed_weight_norm);
  f.adaptive.diving_w1_norm = float_of(t.diving_w1_norm);
  f.adaptive.diving_w2_norm = float_of(t.diving_w2_norm);
  f.steering.b_hat = float_of(t.steering_b_hat);
  f.steering.steering_weight_norm = float_of(t.steering_weight_norm);
  f.guidance.progress_m = progress_m;
  f.guidance.depth_desired_m = float_of(t.depth_desired_m);
  f.guidance.complete = t.complete;
  f.heading.course_desired_rad = float_of(t.course_desired_rad);
  f.heading.heading_desired_rad = float_of(t.heading_desired_rad);
  f.heading.heading_ref_rad = float_of(t.heading_ref_rad);
  f.control.thrust_n = float_of(t.thrust_n);
  f.control.pitch_command_rad = float_of(t.pitch_command_rad);
  f.control.surge_ref_mps = float_of(t.surge_ref_mps);
  f.control.port_saturated = t.thrust_saturated;
  f.control.starboard_saturated = t.thrust_saturated;
  f.control.rudder_saturated = t.rudder_saturated;
  f.control.stern_plane_saturated = t.stern_saturated;
  return f;
}

void apply(const protocol::TlmTracking& m, core::AutopilotTelemetry& t) {
  t.cross_track_m = real_of(m.cross_track_m);
  t.vertical_track_m = real_of(m.vertical_track_m);
  t.speed_error_mps = real_of(m.speed_error_mps);
}

void apply(const protocol::TlmAdaptive& m, core::AutopilotTelemetry& t) {
  t.speed_weight_norm = real_of(m.speed_weight_norm);
  t.diving_w1_norm = real_of(m.diving_w1_norm);
  t.diving_w2_norm = real_of(m.diving_w2_norm);
}

void apply(const protocol::TlmSteering& m, core::AutopilotTelemetry& t) {
  t.steering_b_hat = real_of(m.b_hat);
  t.steering_weight_norm = real_of(m.steering_weight_norm);
}

void apply(const protocol::TlmGuidance& m, core::AutopilotTelemetry& t) {
  t.progress_m = real_of(m.progress_m);
  t.depth_desired_m = real_of(m.depth_desired_m);
  t.complete = m.complete;
}

void apply(const protocol::TlmHeading& m, core::AutopilotTelemetry& t) {
  t.course_desired_rad = real_of(m.course_desired_rad);
  t.heading_desired_rad = real_of(m.heading_desired_rad);
  t.heading_ref_rad = real_of(m.heading_ref_rad);
}

void apply(const protocol::TlmControl& m, core::AutopilotTelemetry& t) {
  t.thrust_n = real_of(m.thrust_n);
  t.pitch_command_rad = real_of(m.pitch_command_rad);
  t.surge_ref_mps = real_of(m.surge_ref_mps);
  t.thrust_saturated = m.port_saturated || m.starboard_saturated;
  t.rudder_saturated = m.rudder_saturated;
  t.stern_saturated = m.stern_plane_saturated;
}

}  // namespace auv::node::inline AUV_CORE_VARIANT
