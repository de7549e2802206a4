// The 6-DOF NPS AUV II plant: Fossen's vector model with the velocity relative to the
// water in every hydrodynamic term, integrated by RK4 at a fixed step.
//
//   (M_RB + M_A) nu_dot = tau_hydro(nu_r) + tau_control(nu_r, act) + tau_crossflow(nu_r)
//                         - C_RB(nu) nu - g(eta) + M_A [nu_c_dot; 0]
//   eta_dot = J(eta) nu,   nu_r = nu - [R^T v_c(z); 0],
//   nu_c_dot = d/dt (R^T v_c(z)) = -omega x nu_c + R^T (dv_c/dz) z_dot
//
// nu is the body velocity over ground. The current v_c is held in time over a step and
// may change with depth (shear): it is taken at the origin's depth at each RK4 stage, and
// the last term of nu_c_dot is its change along the vehicle's vertical path. The M_A term
// keeps the added-mass reaction on d(nu_r)/dt, as it must be.
#pragma once

#include "host_sim/plant/actuators.hpp"
#include "host_sim/plant/eigen_types.hpp"
#include "host_sim/plant/hydrodynamics.hpp"
#include "host_sim/plant/kinematics.hpp"
#include "host_sim/plant/ocean_current.hpp"
#include "host_sim/plant/rigid_body.hpp"
#include "host_sim/plant/vehicle_params.hpp"

namespace auv::sim {

struct PlantConfig {
  VehicleParams vehicle = nps_auv2();
  ActuatorLimits limits{};
  double step_s = 0.01;  ///< RK4 step
};

struct PlantState {
  Vec6 nu = Vec6::Zero();   ///< [u v w p q r], body, over ground
  Vec6 eta = Vec6::Zero();  ///< [x y z phi theta psi], NED
  ActuatorState act{};
  double time_s = 0.0;
};

/// Time derivative of the full state.
struct PlantRates {
  Vec6 nu_dot;
  Vec6 eta_dot;
  ActuatorState act_dot;
};

class Plant {
 public:
  explicit Plant(const PlantConfig& config);

  void reset(const PlantState& state);
  [[nodiscard]] const PlantState& state() const { return state_; }
  [[nodiscard]] const PlantConfig& config() const { return config_; }

  /// One RK4 step of config().step_s with the command (saturated here) and a current
  /// uniform in depth, held over the step.
  void step(const ActuatorCommand& cmd, const Vec3& current_ned);

  /// The same with `current` as it is now, evaluated at each stage's depth.
  void step(const ActuatorCommand& cmd, const OceanCurrent& current);

  /// Integrates `steps` RK4 steps, advancing the current process once per step; the
  /// current at each stage's depth (without shear, exactly step(cmd, velocity_ned())).
  void advance(const ActuatorCommand& cmd, OceanCurrent& current, int steps);

  /// Rates at `s` for an already saturated command, with a uniform current...
  [[nodiscard]] PlantRates rates(const PlantState& s, const ActuatorCommand& saturated_cmd,
                                 const Vec3& current_ned) const;
  /// ... or with the current and its depth gradient at the state's depth.
  [[nodiscard]] PlantRates rates(const PlantState& s, const ActuatorCommand& saturated_cmd,
                                 const CurrentSample& current) const;

  /// The total inertia M = M_RB + M_A.
  [[nodiscard]] const Mat6& mass_matrix() const { return mass_; }

  /// 1/2 nu_r^T M nu_r [J]: kinetic energy relative to the water.
  [[nodiscard]] double kinetic_energy_relative_j(const PlantState& s,
                                                 const Vec3& current_ned) const;

  /// Velocity over ground in NED [m/s].
  [[nodiscard]] static Vec3 velocity_ned(const PlantState& s);

  /// True once the vehicle has been above z = 0 (the model has no free surface).
  [[nodiscard]] bool surfaced() const { return surfaced_; }
  [[nodiscard]] double first_surfaced_time_s() const { return first_surfaced_time_s_; }

  /// False once any state is NaN or infinite.
  [[nodiscard]] bool finite() const;

 private:
  // The state as one vector for RK4: nu (6), eta (6), actuators (4).
  using StateVec = Eigen::Matrix<double, 16, 1>;

  /// sheared: add the current's change along the vertical path (dvel_ddepth_ned used).
  void derivative(const StateVec& x, const AttitudeTrig& trig, const ActuatorCommand& saturated_cmd,
                  const CurrentSample& current, bool sheared, StateVec& x_dot) const;
  /// `current_at(z)` gives the CurrentSample at depth z.
  template <bool kSheared, class CurrentAt>
  void rk4_step(const ActuatorCommand& saturated_cmd, const CurrentAt& current_at);

  PlantConfig config_;
  ScaledCoefficients coefficients_;
  RigidBodyConstants rigid_body_;
  Mat6 mass_rb_;
  Mat6 mass_a_;
  Mat6 mass_;
  Mat6 mass_inverse_;
  PlantState state_{};
  bool surfaced_ = false;
  double first_surfaced_time_s_ = 0.0;
};

/// Relative body velocity nu_r for a state and an NED current.
Vec6 relative_velocity(const PlantState& s, const Vec3& current_ned);

}  // namespace auv::sim
