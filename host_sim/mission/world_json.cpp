// The uncertain world of a scenario as JSON.
#include "host_sim/mission/world_json.hpp"

#include <numbers>

namespace auv::sim {
namespace {
constexpr double kDeg = std::numbers::pi / 180.0;

}  // namespace

nlohmann::ordered_json world_json(const Scenario& s) {
  nlohmann::ordered_json j;
  j["start"] = {{"north_m", s.start_north_m},
                {"east_m", s.start_east_m},
                {"depth_m", s.start_depth_m},
                {"heading_deg", s.start_heading_rad / kDeg},
                {"surge_mps", s.start_surge_mps}};
  const CurrentConfig& c = s.current;
  j["current"] = {{"speed_mps", c.speed_mps},
                  {"direction_deg", c.direction_rad / kDeg},
                  {"vertical_mps", c.vertical_mps},
                  {"shear_mps_per_m", c.shear_mps_per_m},
                  {"veer_deg_per_m", c.veer_rad_per_m / kDeg},
                  {"varying", c.varying}};
  const ModelError& m = s.model_error;
  j["model_error"] = {{"added_mass", m.added_mass},
                      {"inertia", m.inertia},
                      {"linear_damping", m.linear_damping},
                      {"cross_flow_drag", m.cross_flow_drag},
                      {"rudder", m.rudder},
                      {"stern_plane", m.stern_plane},
                      {"thrust", m.thrust},
                      {"net_buoyancy_n", m.net_buoyancy_n},
                      {"cg_offset_x_m", m.cg_offset_x_m},
                      {"cg_offset_z_m", m.cg_offset_z_m}};
  const NavigationErrors& n = s.navigation;
  nlohmann::ordered_json bias;
  for (std::size_t i = 0; i < kNavChannelCount; ++i) {
    const auto ch = static_cast<NavChannel>(i);
    bias[nav_channel_key(ch)] = n.bias[i] / nav_channel_file_to_si(ch);
  }
  j["navigation"] = {{"profile", n.profile},
                     {"position_sigma_m", n.white.position_m},
                     {"depth_sigma_m", n.white.depth_m},
                     {"attitude_sigma_deg", n.white.attitude_rad / kDeg},
                     {"velocity_sigma_mps", n.white.velocity_mps},
                     {"rate_sigma_degps", n.white.rate_radps / kDeg},
                     {"drift_m_per_sqrt_s", n.drift_m_per_sqrt_s},
                     {"latency_ticks", n.latency_ticks},
                     {"drop_rate", n.drop_rate},
                     {"max_consecutive_drops", n.max_consecutive_drops},
                     {"seed", n.seed},
                     {"stream", n.stream},
                     {"bias", bias}};
  const ActuatorErrors& a = s.actuators;
  j["actuators"] = {{"rudder_offset_deg", a.rudder_offset_rad / kDeg},
                    {"stern_offset_deg", a.stern_offset_rad / kDeg},
                    {"rudder_effectiveness", a.rudder_effectiveness},
                    {"stern_effectiveness", a.stern_effectiveness},
                    {"port_thrust", a.port_thrust},
                    {"starboard_thrust", a.starboard_thrust},
                    {"stuck_fin", fin_name(a.stuck_fin)},
                    {"stuck_at_s", a.stuck_at_s},
                    {"stopped_propeller", propeller_name(a.stopped_propeller)},
                    {"stopped_at_s", a.stopped_at_s}};
  return j;
}

}  // namespace auv::sim
