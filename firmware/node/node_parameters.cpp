// Parameter bounds and the autopilot configuration.
#include "firmware/node/node_parameters.hpp"

#include <cmath>

#include "firmware/core/guidance/los.hpp"

namespace auv::node {
namespace {

using protocol::AckResult;

constexpr float kSurgeRefMax_mps = 3.0f;  // NPS AUV II top speed 3.08 m/s
constexpr float kSternRiseMax_rad = 0.349f;
constexpr float kCornerRadiusMin_m = 10.0f;  // below the vehicle's 16 m at full rudder
constexpr float kCornerRadiusMax_m = 200.0f;
constexpr float kTurnPreviewMax_s = 10.0f;

/// A choice of 0 .. last: the value must be exactly one of them.
bool choice(float value, std::uint8_t& out, std::uint8_t last = 1) {
  for (std::uint8_t option = 0; option <= last; ++option) {
    if (value == static_cast<float>(option)) {
      out = option;
      return true;
    }
  }
  return false;
}

bool within(float value, float low, float high) {
  return std::isfinite(value) && value >= low && value <= high;
}

}  // namespace

AckResult set_parameter(NodeParameters& p, std::uint8_t id, float value) {
  std::uint8_t pick = 0;
  switch (id) {
    case param::kController:
      if (!choice(value, pick)) {
        return AckResult::ValueOutOfRange;
      }
      p.controller = pick == 1 ? core::ControllerKind::kBaseline : core::ControllerKind::kAdaptive;
      return AckResult::Accepted;
    case param::kGains:
      if (!choice(value, pick)) {
        return AckResult::ValueOutOfRange;
      }
      p.gains = pick == 1 ? core::GainPreset::kTuned : core::GainPreset::kPaper;
      return AckResult::Accepted;
    case param::kSurgeRef:
      if (!(within(value, 0.0f, kSurgeRefMax_mps) && value > 0.0f)) {
        return AckResult::ValueOutOfRange;
      }
      p.surge_ref_mps = value;
      return AckResult::Accepted;
    case param::kLookaheadFactor:
      if (!within(value, core::guidance::kLookaheadFactorMin,
                  core::guidance::kLookaheadFactorMax)) {
        return AckResult::ValueOutOfRange;
      }
      p.lookahead_factor = value;
      return AckResult::Accepted;
    case param::kGuidanceLaw:
      if (!choice(value, pick, 2)) {
        return AckResult::ValueOutOfRange;
      }
      p.guidance_law = static_cast<core::guidance::GuidanceLaw>(pick);
      return AckResult::Accepted;
    case param::kPropeller:
      if (!choice(value, pick)) {
        return AckResult::ValueOutOfRange;
      }
      p.propeller = pick == 1 ? PropellerKind::kStock : PropellerKind::kPaper;
      return AckResult::Accepted;
    case param::kFailsafeSternRise:
      if (!within(value, 0.0f, kSternRiseMax_rad)) {
        return AckResult::ValueOutOfRange;
      }
      p.failsafe_stern_rise_rad = value;
      return AckResult::Accepted;
    case param::kCornerRadius:
      if (!(value == 0.0f || within(value, kCornerRadiusMin_m, kCornerRadiusMax_m))) {
        return AckResult::ValueOutOfRange;
      }
      p.corner_radius_m = value;
      return AckResult::Accepted;
    case param::kTurnPreview:
      if (!within(value, 0.0f, kTurnPreviewMax_s)) {
        return AckResult::ValueOutOfRange;
      }
      p.turn_preview_s = value;
      return AckResult::Accepted;
    default:
      return AckResult::UnknownId;
  }
}

float parameter_value(const NodeParameters& p, std::uint8_t id) {
  switch (id) {
    case param::kController:
      return p.controller == core::ControllerKind::kBaseline ? 1.0f : 0.0f;
    case param::kGains:
      return p.gains == core::GainPreset::kTuned ? 1.0f : 0.0f;
    case param::kSurgeRef:
      return p.surge_ref_mps;
    case param::kLookaheadFactor:
      return p.lookahead_factor;
    case param::kGuidanceLaw:
      return static_cast<float>(static_cast<std::uint8_t>(p.guidance_law));
    case param::kPropeller:
      return p.propeller == PropellerKind::kStock ? 1.0f : 0.0f;
    case param::kFailsafeSternRise:
      return p.failsafe_stern_rise_rad;
    case param::kCornerRadius:
      return p.corner_radius_m;
    case param::kTurnPreview:
      return p.turn_preview_s;
    default:
      return 0.0f;
  }
}

core::AutopilotConfig make_autopilot_config(const NodeParameters& p) {
  core::AutopilotConfig c = core::AutopilotConfig::make(p.controller, p.gains);
  c.surge_ref_mps = p.surge_ref_mps;
  c.guidance.los.lookahead_factor = p.lookahead_factor;
  core::guidance::use_law(c.guidance, p.guidance_law);
  c.guidance.corner_radius_m = p.corner_radius_m;
  c.guidance.turn_preview_s = p.turn_preview_s;
  if (p.propeller == PropellerKind::kStock) {
    c.use_propellers(core::control::PropellerMapConfig::nps_auv2_stock());
  }
  return c;
}

}  // namespace auv::node
