// Parameter bounds and the autopilot configuration.
#include "firmware/node/node_parameters.hpp"

#include <array>
#include <iterator>

#include "firmware/core/guidance/los.hpp"
#include "firmware/protocol/float_order.hpp"

// Compiled once, in the float build (the core's names below are fl's): the node's
// configuration is the same for both builds (node_parameters.hpp).
namespace auv::node {
namespace {

using protocol::AckResult;

constexpr float kSurgeRefMax_mps = 3.0f;  // NPS AUV II top speed 3.08 m/s
constexpr float kSternRiseMax_rad = 0.349f;
constexpr float kCornerRadiusMin_m = 10.0f;  // below the vehicle's 16 m at full rudder
constexpr float kCornerRadiusMax_m = 200.0f;
constexpr float kTurnPreviewMax_s = 10.0f;
static_assert(kLookaheadFactorMin == core::guidance::kLookaheadFactorMin &&
              kLookaheadFactorMax == core::guidance::kLookaheadFactorMax);

bool positive_or_off(float x) {
  return protocol::float_less_equal(0.0f, x);  // also refuses NaN
}

/// A monitor's limit: its field, and the range one value may take.
struct MonitorParameter {
  float MonitorLimits::*field;
  float low, high;
};

/// Parameters 9-22 in id order. Positions within the survey range (+-1,000 km); times
/// up to a day (mission time: a week), distances to what the vehicle could make of them.
constexpr MonitorParameter kMonitorParameters[] = {
    {&MonitorLimits::arm_tracking_after_s, 0.0f, 86400.0f},
    {&MonitorLimits::cross_track_limit_m, 0.0f, 1000.0f},
    {&MonitorLimits::cross_track_time_s, 0.0f, 86400.0f},
    {&MonitorLimits::progress_window_s, 0.0f, 86400.0f},
    {&MonitorLimits::progress_min_m, 0.0f, 10000.0f},
    {&MonitorLimits::max_depth_m, 0.0f, 1000.0f},
    {&MonitorLimits::box_north_min_m, -1.0e6f, 1.0e6f},
    {&MonitorLimits::box_north_max_m, -1.0e6f, 1.0e6f},
    {&MonitorLimits::box_east_min_m, -1.0e6f, 1.0e6f},
    {&MonitorLimits::box_east_max_m, -1.0e6f, 1.0e6f},
    {&MonitorLimits::max_roll_rad, 0.0f, 3.1416f},
    {&MonitorLimits::max_pitch_rad, 0.0f, 3.1416f},
    {&MonitorLimits::mission_time_s, 0.0f, 604800.0f},
    {&MonitorLimits::navigation_lost_time_s, 0.0f, 3600.0f},
};
static_assert(param::kArmTrackingAfter + std::size(kMonitorParameters) == param::kCount);

/// The monitor parameter of an id, or nullptr.
const MonitorParameter* monitor_parameter(std::uint8_t id) {
  if (id < param::kArmTrackingAfter || id >= param::kCount) {
    return nullptr;
  }
  return &kMonitorParameters[id - param::kArmTrackingAfter];
}

/// The choices' values as floats (written out: an integer to float conversion is a
/// soft-float helper on a core without an FPU).
constexpr std::array<float, 3> kChoices{0.0f, 1.0f, 2.0f};

/// A choice of 0 .. last: the value must be exactly one of them. The comparisons here are
/// protocol/float_order.hpp's, integer only, so that the fixed build needs no FPU.
bool choice(float value, std::uint8_t& out, std::uint8_t last = 1) {
  for (std::uint8_t option = 0; option <= last; ++option) {
    if (protocol::float_equal(value, kChoices[option])) {
      out = option;
      return true;
    }
  }
  return false;
}

bool within(float value, float low, float high) {
  return protocol::is_finite_float(value) && protocol::float_less_equal(low, value) &&
         protocol::float_less_equal(value, high);
}

}  // namespace

AckResult set_parameter(NodeParameters& p, std::uint8_t id, float value) {
  if (const MonitorParameter* m = monitor_parameter(id)) {
    if (!within(value, m->low, m->high)) {
      return AckResult::ValueOutOfRange;
    }
    p.monitors.*(m->field) = value;
    return AckResult::Accepted;
  }
  std::uint8_t pick = 0;
  switch (id) {
    case param::kController:
      if (!choice(value, pick)) {
        return AckResult::ValueOutOfRange;
      }
      p.autopilot.controller =
          pick == 1 ? core::ControllerKind::kBaseline : core::ControllerKind::kAdaptive;
      return AckResult::Accepted;
    case param::kGains:
      if (!choice(value, pick)) {
        return AckResult::ValueOutOfRange;
      }
      p.autopilot.gains = pick == 1 ? core::GainPreset::kTuned : core::GainPreset::kPaper;
      return AckResult::Accepted;
    case param::kSurgeRef:
      if (!(within(value, 0.0f, kSurgeRefMax_mps) && protocol::float_less(0.0f, value))) {
        return AckResult::ValueOutOfRange;
      }
      p.autopilot.surge_ref_mps = value;
      return AckResult::Accepted;
    case param::kLookaheadFactor:
      if (!within(value, kLookaheadFactorMin, kLookaheadFactorMax)) {
        return AckResult::ValueOutOfRange;
      }
      p.autopilot.lookahead_factor = value;
      return AckResult::Accepted;
    case param::kGuidanceLaw:
      if (!choice(value, pick, 2)) {
        return AckResult::ValueOutOfRange;
      }
      p.autopilot.guidance_law = static_cast<core::GuidanceLaw>(pick);
      return AckResult::Accepted;
    case param::kPropeller:
      if (!choice(value, pick)) {
        return AckResult::ValueOutOfRange;
      }
      p.autopilot.stock_propellers = pick == 1;
      return AckResult::Accepted;
    case param::kFailsafeSternRise:
      if (!within(value, 0.0f, kSternRiseMax_rad)) {
        return AckResult::ValueOutOfRange;
      }
      p.failsafe_stern_rise_rad = value;
      return AckResult::Accepted;
    case param::kCornerRadius:
      if (!(protocol::float_equal(value, 0.0f) ||
            within(value, kCornerRadiusMin_m, kCornerRadiusMax_m))) {
        return AckResult::ValueOutOfRange;
      }
      p.autopilot.corner_radius_m = value;
      return AckResult::Accepted;
    case param::kTurnPreview:
      if (!within(value, 0.0f, kTurnPreviewMax_s)) {
        return AckResult::ValueOutOfRange;
      }
      p.autopilot.turn_preview_s = value;
      return AckResult::Accepted;
    default:
      return AckResult::UnknownId;
  }
}

float parameter_value(const NodeParameters& p, std::uint8_t id) {
  if (const MonitorParameter* m = monitor_parameter(id)) {
    return p.monitors.*(m->field);
  }
  switch (id) {
    case param::kController:
      return p.autopilot.controller == core::ControllerKind::kBaseline ? 1.0f : 0.0f;
    case param::kGains:
      return p.autopilot.gains == core::GainPreset::kTuned ? 1.0f : 0.0f;
    case param::kSurgeRef:
      return p.autopilot.surge_ref_mps;
    case param::kLookaheadFactor:
      return p.autopilot.lookahead_factor;
    case param::kGuidanceLaw: {
      const auto law = static_cast<std::uint8_t>(p.autopilot.guidance_law);
      return law < kChoices.size() ? kChoices[law] : 0.0f;
    }
    case param::kPropeller:
      return p.autopilot.stock_propellers ? 1.0f : 0.0f;
    case param::kFailsafeSternRise:
      return p.failsafe_stern_rise_rad;
    case param::kCornerRadius:
      return p.autopilot.corner_radius_m;
    case param::kTurnPreview:
      return p.autopilot.turn_preview_s;
    default:
      return 0.0f;
  }
}

const char* validate(const MonitorLimits& l) {
  const float all[] = {l.arm_tracking_after_s,  l.cross_track_limit_m, l.cross_track_time_s,
                       l.progress_window_s,     l.progress_min_m,      l.max_depth_m,
                       l.max_roll_rad,          l.max_pitch_rad,       l.mission_time_s,
                       l.navigation_lost_time_s};
  for (const float x : all) {
    if (!positive_or_off(x)) {
      return "a monitor limit is negative or not a number";
    }
  }
  if (!protocol::float_less_equal(l.box_north_min_m, l.box_north_max_m) ||
      !protocol::float_less_equal(l.box_east_min_m, l.box_east_max_m)) {
    return "the operating box has a minimum above its maximum";
  }
  return "";
}

}  // namespace auv::node
