// Open-loop manoeuvre runner.
#include "host_sim/maneuver/maneuver.hpp"

#include <cmath>
#include <sstream>

#include "host_sim/plant/kinematics.hpp"

namespace auv::sim {

std::string validate(const ManeuverSpec& s) {
  std::ostringstream err;
  const auto finite = [](double x) { return std::isfinite(x); };
  if (!finite(s.duration_s) || s.duration_s <= 0.0) {
    err << "--duration-s must be > 0 (got " << s.duration_s << ")";
  } else if (!finite(s.rpm) || std::fabs(s.rpm) > s.prop_limit_rpm) {
    err << "--rpm " << s.rpm << " is outside the propeller limit +-" << s.prop_limit_rpm << " rpm";
  } else if (!finite(s.rudder_deg) || std::fabs(s.rudder_deg) > 20.0) {
    err << "--rudder-deg " << s.rudder_deg << " is outside the fin limit +-20 deg";
  } else if (!finite(s.stern_deg) || std::fabs(s.stern_deg) > 20.0) {
    err << "--stern-deg " << s.stern_deg << " is outside the fin limit +-20 deg";
  } else if (s.zigzag_deg &&
             (!finite(*s.zigzag_deg) || *s.zigzag_deg <= 0.0 || *s.zigzag_deg > 20.0)) {
    err << "--zigzag-deg must be in (0, 20] (got " << *s.zigzag_deg << ")";
  } else if (s.zigzag_deg && s.rudder_deg != 0.0) {
    err << "--zigzag-deg and --rudder-deg exclude each other";
  } else if (!finite(s.from_s) || s.from_s < 0.0) {
    err << "--from-s must be >= 0 (got " << s.from_s << ")";
  } else if (s.until_s && (!finite(*s.until_s) || *s.until_s <= s.from_s)) {
    err << "--until-s (" << *s.until_s << ") must be greater than --from-s (" << s.from_s << ")";
  } else if (!finite(s.current.speed_mps) || s.current.speed_mps < 0.0) {
    err << "--current-mps must be >= 0 (got " << s.current.speed_mps << ")";
  } else if (!finite(s.current.direction_rad)) {
    err << "--current-dir-deg must be a finite number";
  } else if (!finite(s.depth_m) || s.depth_m < 0.0) {
    err << "--depth-m must be >= 0 (depth is positive down; got " << s.depth_m << ")";
  } else if (!finite(s.step_s) || s.step_s <= 0.0 || s.step_s > kSamplePeriodS ||
             std::fabs(kSamplePeriodS / s.step_s - std::round(kSamplePeriodS / s.step_s)) > 1e-9) {
    err << "--step-s " << s.step_s << " must divide the 0.1 s sample period";
  }
  return err.str();
}

ZigzagRule::ZigzagRule(double amplitude_rad, double initial_heading_rad)
    : amplitude_rad_(amplitude_rad),
      initial_heading_rad_(initial_heading_rad),
      rudder_rad_(amplitude_rad) {}

double ZigzagRule::rudder_rad(double heading_rad) {
  const double change = wrap_pi(heading_rad - initial_heading_rad_);
  if (std::fabs(change) >= amplitude_rad_) {
    const int side = change > 0.0 ? 1 : -1;
    if (next_side_ == 0 || side == next_side_) {
      rudder_rad_ = -rudder_rad_;
      next_side_ = -side;
    }
  }
  return rudder_rad_;
}

ManeuverResult run_maneuver(
    const ManeuverSpec& spec,
    const std::function<void(const PlantState&, bool surfaced)>& on_sample) {
  PlantConfig config;
  config.limits.prop_limit_rpm = spec.prop_limit_rpm;
  config.step_s = spec.step_s;
  Plant plant(config);
  PlantState start;
  start.eta(2) = spec.depth_m;
  plant.reset(start);
  OceanCurrent current(spec.current);

  const int steps_per_sample = static_cast<int>(std::lround(kSamplePeriodS / spec.step_s));
  const int samples = static_cast<int>(std::lround(spec.duration_s / kSamplePeriodS));
  const double until_s = spec.until_s.value_or(spec.duration_s + 1.0);
  std::optional<ZigzagRule> zigzag;

  ManeuverResult result;
  for (int k = 0;; ++k) {
    const PlantState& s = plant.state();
    on_sample(s, plant.surfaced());
    ++result.samples;
    if (!plant.finite()) {
      result.finite = false;
      break;
    }
    if (k == samples) {
      break;
    }
    // Commands change at sample instants only, as a 10 Hz controller would.
    const double t = k * kSamplePeriodS;
    const bool fins_on = t >= spec.from_s - 1e-9 && t < until_s - 1e-9;
    ActuatorCommand cmd;
    cmd.rpm_port = cmd.rpm_stbd = spec.rpm;
    if (fins_on) {
      cmd.stern_rad = spec.stern_deg * kDegToRad;
      if (spec.zigzag_deg) {
        if (!zigzag) {
          zigzag.emplace(*spec.zigzag_deg * kDegToRad, s.eta(5));
        }
        cmd.rudder_rad = zigzag->rudder_rad(s.eta(5));
      } else {
        cmd.rudder_rad = spec.rudder_deg * kDegToRad;
      }
    }
    plant.advance(cmd, current, steps_per_sample);
  }
  result.surfaced = plant.surfaced();
  result.first_surfaced_time_s = plant.first_surfaced_time_s();
  return result;
}

}  // namespace auv::sim
