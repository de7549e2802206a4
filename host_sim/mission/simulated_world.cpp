// The world around the firmware, per tick.
#include "host_sim/mission/simulated_world.hpp"

#include <cmath>
#include <cstdint>

#include "host_sim/uncertainty/model_error.hpp"

namespace auv::sim {
namespace {

PlantConfig plant_config_for(const Scenario& s, double step_s,
                             const std::optional<ActuatorLimits>& actuators) {
  PlantConfig c;
  c.vehicle = perturbed_vehicle(nps_auv2(), s.model_error, s.actuators);
  c.step_s = step_s;
  c.limits.prop_limit_rpm = s.propeller == "stock" ? kStockPropLimitRpm : kPaperPropLimitRpm;
  if (actuators) {
    c.limits = *actuators;
  }
  return c;
}

std::size_t at(NavChannel c) {
  return static_cast<std::size_t>(c);
}

}  // namespace

NavChannelValues nav_channels_from_truth(const PlantState& truth, const Vec3& current_ned) {
  const Vec6 nu_r = relative_velocity(truth, current_ned);
  const Vec3 ground = Plant::velocity_ned(truth);
  NavChannelValues v{};
  v[at(NavChannel::kNorth)] = truth.eta(0);
  v[at(NavChannel::kEast)] = truth.eta(1);
  v[at(NavChannel::kDepth)] = truth.eta(2);
  v[at(NavChannel::kRoll)] = truth.eta(3);
  v[at(NavChannel::kPitch)] = truth.eta(4);
  v[at(NavChannel::kYaw)] = truth.eta(5);
  v[at(NavChannel::kSurge)] = nu_r(0);
  v[at(NavChannel::kSway)] = nu_r(1);
  v[at(NavChannel::kHeave)] = nu_r(2);
  v[at(NavChannel::kRollRate)] = truth.nu(3);
  v[at(NavChannel::kPitchRate)] = truth.nu(4);
  v[at(NavChannel::kYawRate)] = truth.nu(5);
  v[at(NavChannel::kGroundNorth)] = ground(0);
  v[at(NavChannel::kGroundEast)] = ground(1);
  v[at(NavChannel::kGroundDown)] = ground(2);
  return v;
}

node::GridOrigin follow_origin(node::GridOrigin origin, double north_m, double east_m) {
  if (std::fabs(north_m - origin.north_km * 1000.0) <= kOriginFollowM &&
      std::fabs(east_m - origin.east_km * 1000.0) <= kOriginFollowM) {
    return origin;
  }
  return node::GridOrigin{static_cast<std::int32_t>(std::lround(north_m / 1000.0)),
                          static_cast<std::int32_t>(std::lround(east_m / 1000.0))};
}

core::NavSample nav_sample_from_channels(const NavChannelValues& v, double time_s,
                                         node::GridOrigin origin) {
  const auto f = [](double x) { return static_cast<float>(x); };
  core::NavSample n;
  n.time_s = f(time_s);
  n.north_m = f(v[at(NavChannel::kNorth)] - origin.north_km * 1000.0);
  n.east_m = f(v[at(NavChannel::kEast)] - origin.east_km * 1000.0);
  n.depth_m = f(v[at(NavChannel::kDepth)]);
  n.roll_rad = f(v[at(NavChannel::kRoll)]);
  n.pitch_rad = f(v[at(NavChannel::kPitch)]);
  n.yaw_rad = f(v[at(NavChannel::kYaw)]);
  n.surge_mps = f(v[at(NavChannel::kSurge)]);
  n.sway_mps = f(v[at(NavChannel::kSway)]);
  n.heave_mps = f(v[at(NavChannel::kHeave)]);
  n.roll_rate_rps = f(v[at(NavChannel::kRollRate)]);
  n.pitch_rate_rps = f(v[at(NavChannel::kPitchRate)]);
  n.yaw_rate_rps = f(v[at(NavChannel::kYawRate)]);
  n.ground_north_mps = f(v[at(NavChannel::kGroundNorth)]);
  n.ground_east_mps = f(v[at(NavChannel::kGroundEast)]);
  n.ground_down_mps = f(v[at(NavChannel::kGroundDown)]);
  n.valid = true;
  return n;
}

SimulatedWorld::SimulatedWorld(const Scenario& scenario, double step_s, double period_s,
                               const std::optional<ActuatorLimits>& actuators)
    : plant_(plant_config_for(scenario, step_s, actuators)),
      current_(scenario.current),
      nav_errors_(scenario.navigation, period_s),
      actuators_(scenario.actuators),
      track_(scenario.path),
      period_s_(period_s),
      steps_per_tick_(static_cast<int>(std::lround(period_s / step_s))) {
  PlantState start;
  start.eta << scenario.start_north_m, scenario.start_east_m, scenario.start_depth_m, 0.0, 0.0,
      scenario.start_heading_rad;
  start.nu(0) = scenario.start_surge_mps;
  plant_.reset(start);
}

WorldSample SimulatedWorld::sample(int k) {
  WorldSample w;
  w.time_s = k * period_s_;
  w.truth = plant_.state();
  w.truth.time_s = w.time_s;
  w.current_ned = current_.velocity_ned_at(w.truth.eta(2));
  w.surge_rel_mps = relative_velocity(w.truth, w.current_ned)(0);
  w.track = track_.at(w.truth.eta(0), w.truth.eta(1), w.truth.eta(2));
  const NavOutput out = nav_errors_.at_tick(k, nav_channels_from_truth(w.truth, w.current_ned));
  w.nav_available = out.send;
  // The navigation moves its origin with what it reports (its own, noisy, position).
  nav_origin_ = follow_origin(nav_origin_, out.values[at(NavChannel::kNorth)],
                              out.values[at(NavChannel::kEast)]);
  w.nav_origin = nav_origin_;
  w.nav = nav_sample_from_channels(out.values, w.time_s, nav_origin_);
  return w;
}

void SimulatedWorld::act(double t_s, const core::ActuatorCommand& c) {
  const ActuatorCommand wanted{c.rudder_rad, c.stern_rad, c.rpm_port, c.rpm_stbd};
  plant_.advance(actuators_.applied(t_s, wanted, plant_.state().act), current_, steps_per_tick_);
}

}  // namespace auv::sim
