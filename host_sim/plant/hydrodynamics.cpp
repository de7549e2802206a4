// NPS AUV II force model. Terms and coefficients from Healey & Lienard (1993); the bow
// planes of the original vehicle are absent (delta_b = 0), so their terms are omitted.
#include "host_sim/plant/hydrodynamics.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace auv::sim {
namespace {

struct Scales {
  double r2, r3, r4, r5;
};

Scales scales(const VehicleParams& p) {
  const double half_rho = 0.5 * p.water_density_kgpm3;
  const double l = p.length_m;
  return {half_rho * l * l, half_rho * l * l * l, half_rho * l * l * l * l,
          half_rho * l * l * l * l * l};
}

double rpm_to_radps(double rpm) {
  return rpm * 2.0 * std::numbers::pi / 60.0;
}

}  // namespace

Vec6 velocity_forces(const VehicleParams& p, const Vec6& nu_r) {
  const auto [r2, r3, r4, r5] = scales(p);
  const HydroDerivatives& d = p.d;
  const double u = nu_r(0), v = nu_r(1), w = nu_r(2), pr = nu_r(3), q = nu_r(4), r = nu_r(5);
  Vec6 f;
  f(0) = r2 * (d.Xvv * v * v + d.Xww * w * w) +
         r3 * (d.Xvr * v * r + d.Xwq * w * q + d.Xvp * v * pr) +
         r4 * (d.Xqq * q * q + d.Xrr * r * r + d.Xpr * pr * r + d.Xpp * pr * pr);
  f(1) = r2 * (d.Yv * u * v + d.Yvw * v * w) +
         r3 * (d.Yp * u * pr + d.Yr * u * r + d.Yvq * v * q + d.Ywp * w * pr + d.Ywr * w * r) +
         r4 * (d.Ypq * pr * q + d.Yqr * q * r);
  f(2) = r2 * (d.Zw * u * w + d.Zvv * v * v) +
         r3 * (d.Zq * u * q + d.Zvp * v * pr + d.Zvr * v * r) +
         r4 * (d.Zpp * pr * pr + d.Zpr * pr * r + d.Zrr * r * r);
  f(3) = r3 * (d.Kv * u * v + d.Kvw * v * w) +
         r4 * (d.Kp * u * pr + d.Kr * u * r + d.Kvq * v * q + d.Kwp * w * pr + d.Kwr * w * r) +
         r5 * (d.Kpq * pr * q + d.Kqr * q * r);
  f(4) = r3 * (d.Muw * u * w + d.Mvv * v * v) +
         r4 * (d.Muq * u * q + d.Mvp * v * pr + d.Mvr * v * r) +
         r5 * (d.Mpp * pr * pr + d.Mpr * pr * r + d.Mrr * r * r);
  f(5) = r3 * (d.Nv * u * v + d.Nvw * v * w) +
         r4 * (d.Np * u * pr + d.Nr * u * r + d.Nvq * v * q + d.Nwp * w * pr + d.Nwr * w * r) +
         r5 * (d.Npq * pr * q + d.Nqr * q * r);
  return f;
}

double propeller_thrust_n(const VehicleParams& p, double rpm) {
  const double r2 = scales(p).r2;
  const double advance = p.prop_advance_m * rpm_to_radps(rpm);  // [m/s]
  return 0.5 * r2 * p.cd0 * advance * std::fabs(advance);
}

double propeller_wash_factor(const VehicleParams& p, double rpm, double u_r_mps) {
  // Healey: prop = 0.012 n / u, Ct = 0.008 L^2 |prop| prop / 2, Ct1 = 0.008 L^2 / 2,
  // epsilon = -1 + sign(n)/sign(u) (sqrt(Ct + 1) - 1) / (sqrt(Ct1 + 1) - 1).
  // The factor describes the slipstream of a propeller driving the vehicle ahead. A stopped
  // or reversing propeller, or water arriving from astern, puts no wash over the fins:
  // epsilon = -1, the published value at n = 0 (the formula itself would make astern rpm
  // or astern flow *raise* the fin authority, up to 26 times). With headway below
  // kWashMinSpeedMps the factor is held at its value there (1/u); the forces it scales
  // carry u or u^2, so they still vanish continuously at u = 0.
  if (rpm <= 0.0 || u_r_mps <= 0.0) {
    return -1.0;  // no slipstream over the fins: a stopped or reversing propeller, or flow from
                  // astern
  }
  const double u = std::max(u_r_mps, kWashMinSpeedMps);
  const double l2 = p.length_m * p.length_m;
  const double prop = p.prop_advance_m * rpm_to_radps(rpm) / u;
  const double ct = 0.004 * l2 * prop * prop;
  const double ct1 = 0.004 * l2;
  return -1.0 + (std::sqrt(ct + 1.0) - 1.0) / (std::sqrt(ct1 + 1.0) - 1.0);
}

Vec6 control_forces(const VehicleParams& p, const Vec6& nu_r, const ActuatorState& act) {
  const auto [r2, r3, r4, r5] = scales(p);
  (void)r5;
  const HydroDerivatives& d = p.d;
  const double u = nu_r(0), v = nu_r(1), w = nu_r(2), pr = nu_r(3), q = nu_r(4), r = nu_r(5);
  const double dr = act.rudder_rad, ds = act.stern_rad;
  // u|u| instead of u^2: fin lift and induced drag reverse with the flow.
  const double uu = u * std::fabs(u);

  // Equivalent single shaft: the rpm whose thrust equals the mean of the two propellers.
  const double mean_n_abs_n =
      0.5 * (act.rpm_port * std::fabs(act.rpm_port) + act.rpm_stbd * std::fabs(act.rpm_stbd));
  const double rpm_equiv = std::copysign(std::sqrt(std::fabs(mean_n_abs_n)), mean_n_abs_n);
  const double eps = propeller_wash_factor(p, rpm_equiv, u);

  const double thrust_port = propeller_thrust_n(p, act.rpm_port);
  const double thrust_stbd = propeller_thrust_n(p, act.rpm_stbd);
  const double hull_drag = -r2 * p.cd0 * uu;  // Healey's "-1" in Xprop = Cd0 (|prop| prop - 1)

  Vec6 f;
  f(0) = r3 * (d.Xrdr * u * r * dr + d.Xqds * u * q * ds) +
         r2 * (d.Xvdr * u * v * dr + d.Xwds * u * w * ds +
               (d.Xdsds * ds * ds + d.Xdrdr * dr * dr) * uu) +
         (r3 * d.Xqdsn * u * q * ds + r2 * (d.Xwdsn * u * w * ds + d.Xdsdsn * uu * ds * ds)) * eps +
         thrust_port + thrust_stbd + hull_drag;
  f(1) = r2 * d.Ydr * uu * dr;
  f(2) =
      r2 * d.Zds * uu * ds + (r3 * d.Zqn * u * q + r2 * (d.Zwn * u * w + d.Zdsn * uu * ds)) * eps;
  f(3) = r4 * d.Kpn * u * pr * eps;
  f(4) =
      r3 * d.Mds * uu * ds + (r4 * d.Mqn * u * q + r3 * (d.Mwn * u * w + d.Mdsn * uu * ds)) * eps;
  // Port propeller at y = -offset pushes the bow to starboard (positive yaw).
  f(5) = r3 * d.Ndr * uu * dr + p.prop_lateral_offset_m * (thrust_port - thrust_stbd);
  return f;
}

Vec6 cross_flow_drag(const VehicleParams& p, const Vec6& nu_r) {
  const double v = nu_r(1), w = nu_r(2), q = nu_r(4), r = nu_r(5);
  const int n = p.cross_flow_strips;
  const double dx = p.length_m / n;
  const double k_y = 0.5 * p.water_density_kgpm3 * p.cd_sway * p.strip_height_m * dx;
  const double k_z = 0.5 * p.water_density_kgpm3 * p.cd_heave * p.strip_breadth_m * dx;
  double fy = 0.0, fz = 0.0, mm = 0.0, nn = 0.0;
  for (int i = 0; i < n; ++i) {
    const double x = -0.5 * p.length_m + (i + 0.5) * dx;  // strip centre, positive forward
    const double v_local = v + x * r;                     // (u, v, w) + (p, q, r) x (x, 0, 0)
    const double w_local = w - x * q;
    const double speed = std::sqrt(v_local * v_local + w_local * w_local);
    const double dy = -k_y * speed * v_local;
    const double dz = -k_z * speed * w_local;
    fy += dy;
    fz += dz;
    mm += -x * dz;  // moment of (0, dy, dz) applied at (x, 0, 0)
    nn += x * dy;
  }
  Vec6 f;
  f << 0.0, fy, fz, 0.0, mm, nn;
  return f;
}

}  // namespace auv::sim
