// Reduced plant models the control tests fly against: the controller runs at T = 0.1 s
// (zero-order hold), the plant is integrated by RK4 at 0.01 s. Plant states are double (the
// test's truth), the controllers see Real.
//
//   SurgePlant  m du/dt = X_uu u|u| + X_prop + d_u                      (paper eq. 3)
//   PitchPlant  dz/dt = -u0 sin(theta) + dz_1, dtheta/dt = q,
//               dq/dt = b (M_uq u0 q - z_G W sin(theta)) + b M_ds u0^2 delta_s  (PAPER_NOTES 3)
//   YawPlant    dpsi/dt = r, dr/dt = -a r + b_psi delta_r + d           (paper eq. 46)
// Fins follow their command through a first-order lag (0.1 s, as the vehicle's servos;
// fin_lag_s <= 0: an ideal servo).
#pragma once

#include <cmath>

#include "firmware/core/control/nps_auv2_nominal.hpp"

namespace control_test {

inline constexpr double kControlPeriodS = 0.1;
inline constexpr double kPlantStepS = 0.01;
inline constexpr int kSubSteps = 10;
inline constexpr double kFinLagS = 0.1;
inline constexpr double kPi = 3.14159265358979323846;

inline double deg(double degrees) {
  return degrees * kPi / 180.0;
}

inline double wrap_pi(double a) {
  double w = std::fmod(a + kPi, 2.0 * kPi);
  if (w <= 0.0)
    w += 2.0 * kPi;
  return w - kPi;
}

/// Nominal NPS AUV II in double (for the plants; the controllers use their own presets).
struct Nominal {
  double m_u, x_uu, iy, m_uq, m_ds, zgw, iz, n_ur, n_dr;
  Nominal() {
    const auto n = auv::core::control::nps_auv2_nominal();
    m_u = n.surge_mass_kg;
    x_uu = n.surge_drag_n_per_mps2;
    iy = n.pitch_inertia_kgm2;
    m_uq = n.pitch_damping_nms_per_mps;
    m_ds = n.stern_moment_nm_per_rad_mps2;
    zgw = n.restoring_moment_nm;
    iz = n.yaw_inertia_kgm2;
    n_ur = n.yaw_damping_nms_per_mps;
    n_dr = n.rudder_moment_nm_per_rad_mps2;
  }
};

struct SurgePlant {
  double mass_kg;  ///< true m_u
  double drag;     ///< X_uu (< 0)
  double disturbance_n;
  double u = 0.0;

  double accel(double uu, double thrust) const {
    return (drag * uu * std::fabs(uu) + thrust + disturbance_n) / mass_kg;
  }
  /// Holds `thrust_n` over one control period.
  void step(double thrust_n) {
    for (int i = 0; i < kSubSteps; ++i) {
      const double h = kPlantStepS;
      const double k1 = accel(u, thrust_n);
      const double k2 = accel(u + 0.5 * h * k1, thrust_n);
      const double k3 = accel(u + 0.5 * h * k2, thrust_n);
      const double k4 = accel(u + h * k3, thrust_n);
      u += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    }
  }
};

struct PitchPlant {
  double u0;         ///< surge speed [m/s]
  double b;          ///< true 1/(I_y - M_qdot)
  double m_uq;       ///< true M_uq
  double m_ds;       ///< true M_ds
  double zgw;        ///< true z_G W
  double heave_mps;  ///< dz_1
  double z = 0.0, theta = 0.0, q = 0.0, fin = 0.0;
  double fin_lag_s = kFinLagS;
  int sub_steps = kSubSteps;  ///< plant steps of 0.01 s per call of step()

  struct D {
    double z, theta, q, fin;
  };
  D deriv(double zz, double th, double qq, double f, double cmd) const {
    (void)zz;
    const double fq = b * (m_uq * u0 * qq - zgw * std::sin(th));
    return {-u0 * std::sin(th) + heave_mps, qq, fq + b * m_ds * u0 * u0 * f,
            fin_lag_s > 0.0 ? (cmd - f) / fin_lag_s : 0.0};
  }
  void step(double cmd) {
    if (fin_lag_s <= 0.0)
      fin = cmd;  // ideal servo
    for (int i = 0; i < sub_steps; ++i) {
      const double h = kPlantStepS;
      const D k1 = deriv(z, theta, q, fin, cmd);
      const D k2 = deriv(z + 0.5 * h * k1.z, theta + 0.5 * h * k1.theta, q + 0.5 * h * k1.q,
                         fin + 0.5 * h * k1.fin, cmd);
      const D k3 = deriv(z + 0.5 * h * k2.z, theta + 0.5 * h * k2.theta, q + 0.5 * h * k2.q,
                         fin + 0.5 * h * k2.fin, cmd);
      const D k4 = deriv(z + h * k3.z, theta + h * k3.theta, q + h * k3.q, fin + h * k3.fin, cmd);
      z += h / 6.0 * (k1.z + 2.0 * k2.z + 2.0 * k3.z + k4.z);
      theta += h / 6.0 * (k1.theta + 2.0 * k2.theta + 2.0 * k3.theta + k4.theta);
      q += h / 6.0 * (k1.q + 2.0 * k2.q + 2.0 * k3.q + k4.q);
      fin += h / 6.0 * (k1.fin + 2.0 * k2.fin + 2.0 * k3.fin + k4.fin);
    }
  }
};

struct YawPlant {
  double damping;      ///< a > 0 [1/s]
  double b;            ///< true b_psi [1/s^2 per rad] (NPS: < 0)
  double disturbance;  ///< d [rad/s^2]
  double psi = 0.0, r = 0.0, fin = 0.0;
  double fin_lag_s = kFinLagS;
  int sub_steps = kSubSteps;  ///< plant steps of 0.01 s per call of step()

  struct D {
    double psi, r, fin;
  };
  D deriv(double rr, double f, double cmd) const {
    return {rr, -damping * rr + b * f + disturbance, fin_lag_s > 0.0 ? (cmd - f) / fin_lag_s : 0.0};
  }
  void step(double cmd) {
    if (fin_lag_s <= 0.0)
      fin = cmd;  // ideal servo
    for (int i = 0; i < sub_steps; ++i) {
      const double h = kPlantStepS;
      const D k1 = deriv(r, fin, cmd);
      const D k2 = deriv(r + 0.5 * h * k1.r, fin + 0.5 * h * k1.fin, cmd);
      const D k3 = deriv(r + 0.5 * h * k2.r, fin + 0.5 * h * k2.fin, cmd);
      const D k4 = deriv(r + h * k3.r, fin + h * k3.fin, cmd);
      psi += h / 6.0 * (k1.psi + 2.0 * k2.psi + 2.0 * k3.psi + k4.psi);
      r += h / 6.0 * (k1.r + 2.0 * k2.r + 2.0 * k3.r + k4.r);
      fin += h / 6.0 * (k1.fin + 2.0 * k2.fin + 2.0 * k3.fin + k4.fin);
    }
    psi = wrap_pi(psi);
  }
};

}  // namespace control_test
