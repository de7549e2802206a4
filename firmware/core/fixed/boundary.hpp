// The boundary between a float program and the fixed-point core: plain records of float32
// values (the same in both builds) and the field lists both sides walk in the same order.
//
// The float side (fixed_core_autopilot.cpp, compiled for float) copies NavSample and
// PathSegment into records and AutopilotOutput out of one (the AutopilotSetup is the same
// type in both builds and crosses as it is); the fixed side
// (fixed_core_bridge.cpp, compiled for fixed point) converts each float to its Q format
// (q_convert.hpp: rounded to nearest, saturated) and back. The visitors are templates, so
// one list serves the float and the fixed structs; a field added to a struct and not here
// is caught by the static_asserts on the field counts in both sources.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

namespace auv::core::boundary {

inline constexpr std::size_t kNavValues = 16;
inline constexpr std::size_t kSegmentValues = 13;
inline constexpr std::size_t kOutputValues = 24;
inline constexpr std::size_t kOutputFlags = 4;

struct Nav {
  std::array<float, kNavValues> values{};
  bool valid = false;  ///< false also when a value was not finite (fixed point has no NaN)
};

struct Segment {
  std::uint8_t kind = 0;       ///< SegmentKind
  std::uint8_t direction = 0;  ///< TurnDirection
  std::array<float, kSegmentValues> values{};
};

struct Output {
  std::array<float, kOutputValues> values{};
  std::array<bool, kOutputFlags> flags{};
  std::uint8_t segment_index = 0;
  std::uint8_t status = 0;  ///< AutopilotStatus
};

/// NavSample's Real fields, in record order.
template <class Sample, class F>
constexpr void visit_nav(Sample& s, F&& f) {
  f(s.time_s);
  f(s.north_m);
  f(s.east_m);
  f(s.depth_m);
  f(s.roll_rad);
  f(s.pitch_rad);
  f(s.yaw_rad);
  f(s.surge_mps);
  f(s.sway_mps);
  f(s.heave_mps);
  f(s.roll_rate_rps);
  f(s.pitch_rate_rps);
  f(s.yaw_rate_rps);
  f(s.ground_north_mps);
  f(s.ground_east_mps);
  f(s.ground_down_mps);
}

/// PathSegment's Real fields (the line's and the arc's), in record order.
template <class PathSegment, class F>
constexpr void visit_segment(PathSegment& s, F&& f) {
  f(s.line.start.north_m);
  f(s.line.start.east_m);
  f(s.line.start.down_m);
  f(s.line.end.north_m);
  f(s.line.end.east_m);
  f(s.line.end.down_m);
  f(s.arc.centre_north_m);
  f(s.arc.centre_east_m);
  f(s.arc.radius_m);
  f(s.arc.start_bearing_rad);
  f(s.arc.sweep_rad);
  f(s.arc.start_depth_m);
  f(s.arc.depth_change_per_turn_m);
}

/// AutopilotOutput's Real fields (command, then telemetry), in record order.
template <class AutopilotOutput, class F>
constexpr void visit_output(AutopilotOutput& o, F&& f) {
  f(o.command.rpm_port);
  f(o.command.rpm_stbd);
  f(o.command.rudder_rad);
  f(o.command.stern_rad);
  auto& t = o.telemetry;
  f(t.cross_track_m);
  f(t.vertical_track_m);
  f(t.speed_error_mps);
  f(t.heading_error_rad);
  f(t.course_desired_rad);
  f(t.heading_desired_rad);
  f(t.heading_ref_rad);
  f(t.heading_rate_ref_rps);
  f(t.depth_desired_m);
  f(t.depth_rate_desired_mps);
  f(t.surge_ref_mps);
  f(t.crab_rad);
  f(t.progress_m);
  f(t.thrust_n);
  f(t.speed_weight_norm);
  f(t.diving_w1_norm);
  f(t.diving_w2_norm);
  f(t.steering_weight_norm);
  f(t.steering_b_hat);
  f(t.pitch_command_rad);
}

/// AutopilotOutput's flags, in record order.
template <class AutopilotOutput, class F>
constexpr void visit_output_flags(AutopilotOutput& o, F&& f) {
  f(o.telemetry.rudder_saturated);
  f(o.telemetry.stern_saturated);
  f(o.telemetry.thrust_saturated);
  f(o.telemetry.complete);
}

/// How many fields a visitor walks (for the static_asserts).
template <class T, class Visit>
constexpr std::size_t count_fields(Visit visit) {
  T value{};
  std::size_t n = 0;
  visit(value, [&n](auto&) { ++n; });
  return n;
}

}  // namespace auv::core::boundary
