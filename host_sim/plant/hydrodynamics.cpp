// NPS AUV II force model. Terms and coefficients from Healey & Lienard (1993); the bow
// planes of the original vehicle are absent (delta_b = 0), so their terms are omitted.
#include "host_sim/plant/hydrodynamics.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numbers>

namespace auv::sim {
namespace {

constexpr double kRadpsPerRpm = 2.0 * std::numbers::pi / 60.0;

// Healey's Ct = 0.008 L^2 |prop| prop / 2 per prop^2.
constexpr double kWashCtPerL2 = 0.004;

// The products of the relative velocities that the force model uses, formed once.
struct Products {
  double u, v, w, p, q, r;
  double uv, uw, up, uq, ur, vv, ww, vw, vp, vq, vr, wp, wq, wr, pp, pq, pr, qq, qr, rr;
  double uu;  // u|u|: fin lift and induced drag reverse with the flow
};

[[gnu::always_inline]] inline Products products(const Vec6& nu_r) {
  Products m;
  m.u = nu_r(0), m.v = nu_r(1), m.w = nu_r(2), m.p = nu_r(3), m.q = nu_r(4), m.r = nu_r(5);
  m.uv = m.u * m.v, m.uw = m.u * m.w, m.up = m.u * m.p, m.uq = m.u * m.q, m.ur = m.u * m.r;
  m.vv = m.v * m.v, m.ww = m.w * m.w, m.vw = m.v * m.w, m.vp = m.v * m.p, m.vq = m.v * m.q;
  m.vr = m.v * m.r, m.wp = m.w * m.p, m.wq = m.w * m.q, m.wr = m.w * m.r, m.pp = m.p * m.p;
  m.pq = m.p * m.q, m.pr = m.p * m.r, m.qq = m.q * m.q, m.qr = m.q * m.r, m.rr = m.r * m.r;
  m.uu = m.u * std::fabs(m.u);
  return m;
}

// The three parts write or add into f, so that the plant's sum needs no temporaries.
[[gnu::always_inline]] inline void velocity_terms(const ScaledCoefficients& c, const Products& m,
                                                  Vec6& f) {
  f(0) = c.Xvv * m.vv + c.Xww * m.ww + c.Xvr * m.vr + c.Xwq * m.wq + c.Xvp * m.vp + c.Xqq * m.qq +
         c.Xrr * m.rr + c.Xpr * m.pr + c.Xpp * m.pp;
  f(1) = c.Yv * m.uv + c.Yvw * m.vw + c.Yp * m.up + c.Yr * m.ur + c.Yvq * m.vq + c.Ywp * m.wp +
         c.Ywr * m.wr + c.Ypq * m.pq + c.Yqr * m.qr;
  f(2) = c.Zw * m.uw + c.Zvv * m.vv + c.Zq * m.uq + c.Zvp * m.vp + c.Zvr * m.vr + c.Zpp * m.pp +
         c.Zpr * m.pr + c.Zrr * m.rr;
  f(3) = c.Kv * m.uv + c.Kvw * m.vw + c.Kp * m.up + c.Kr * m.ur + c.Kvq * m.vq + c.Kwp * m.wp +
         c.Kwr * m.wr + c.Kpq * m.pq + c.Kqr * m.qr;
  f(4) = c.Muw * m.uw + c.Mvv * m.vv + c.Muq * m.uq + c.Mvp * m.vp + c.Mvr * m.vr + c.Mpp * m.pp +
         c.Mpr * m.pr + c.Mrr * m.rr;
  f(5) = c.Nv * m.uv + c.Nvw * m.vw + c.Np * m.up + c.Nr * m.ur + c.Nvq * m.vq + c.Nwp * m.wp +
         c.Nwr * m.wr + c.Npq * m.pq + c.Nqr * m.qr;
}

[[gnu::always_inline]] inline double wash_factor(const ScaledCoefficients& c, double rpm_abs_rpm,
                                                 double u_r_mps) {
  // Healey: prop = 0.012 n / u, Ct = 0.008 L^2 |prop| prop / 2, Ct1 = 0.008 L^2 / 2,
  // epsilon = -1 + sign(n)/sign(u) (sqrt(Ct + 1) - 1) / (sqrt(Ct1 + 1) - 1).
  // The factor describes the slipstream of a propeller driving the vehicle ahead. A stopped
  // or reversing propeller, or water arriving from astern, puts no wash over the fins:
  // epsilon = -1, the published value at n = 0 (the formula itself would make astern rpm
  // or astern flow *raise* the fin authority, up to 26 times). With headway below
  // kWashMinSpeedMps the factor is held at its value there (1/u); the forces it scales
  // carry u or u^2, so they still vanish continuously at u = 0.
  if (rpm_abs_rpm <= 0.0 || u_r_mps <= 0.0) {
    return -1.0;
  }
  const double u = std::max(u_r_mps, kWashMinSpeedMps);
  // sqrt(Ct + 1) - 1 = (sqrt(Ct u^2 + u^2) - u) / u: the square root and the division run
  // side by side instead of one after the other (this is on the stage's critical path).
  const double inv_u = 1.0 / u;
  const double root = std::sqrt(c.ct_per_rpm2_mps2 * rpm_abs_rpm + u * u);
  return -1.0 + (root - u) * inv_u * c.inv_wash_ct1_term;
}

[[gnu::always_inline]] inline void add_control_terms(const ScaledCoefficients& c, const Products& m,
                                                     const ActuatorState& act, Vec6& f) {
  const double dr = act.rudder_rad, ds = act.stern_rad;
  const double n2_port = act.rpm_port * std::fabs(act.rpm_port);
  const double n2_stbd = act.rpm_stbd * std::fabs(act.rpm_stbd);
  // Equivalent single shaft: the rpm whose thrust equals the mean of the two propellers.
  // Ct is a thrust loading, so a weak propeller (thrust factor < 1) adds less slipstream.
  const double eps =
      wash_factor(c, 0.5 * (c.thrust_factor_port * n2_port + c.thrust_factor_stbd * n2_stbd), m.u);
  const double thrust_port = c.thrust_port_n_per_rpm2 * n2_port;
  const double thrust_stbd = c.thrust_stbd_n_per_rpm2 * n2_stbd;
  const double uq_ds = m.uq * ds, uw_ds = m.uw * ds, uu_ds = m.uu * ds;
  const double uu_dr = m.uu * dr;

  f(0) += c.Xrdr * m.ur * dr + c.Xqds * uq_ds + c.Xvdr * m.uv * dr + c.Xwds * uw_ds +
          (c.Xdsds * ds * ds + c.Xdrdr * dr * dr) * m.uu +
          (c.Xqdsn * uq_ds + c.Xwdsn * uw_ds + c.Xdsdsn * uu_ds * ds) * eps + thrust_port +
          thrust_stbd - c.hull_drag_n_per_mps2 * m.uu;
  f(1) += c.Ydr * uu_dr;
  f(2) += c.Zds * uu_ds + (c.Zqn * m.uq + c.Zwn * m.uw + c.Zdsn * uu_ds) * eps;
  f(3) += c.Kpn * m.up * eps;
  f(4) += c.Mds * uu_ds + (c.Mqn * m.uq + c.Mwn * m.uw + c.Mdsn * uu_ds) * eps;
  // Port propeller at y = -offset pushes the bow to starboard (positive yaw).
  f(5) += c.Ndr * uu_dr + c.prop_lateral_offset_m * (thrust_port - thrust_stbd);
}

[[gnu::always_inline]] inline void add_cross_flow_terms(const ScaledCoefficients& c, double v,
                                                        double w, double q, double r, Vec6& f) {
  // Strip i at x_i sees (v + x_i r, w - x_i q) and the drag -k |U_i| (v + x_i r, w - x_i q),
  // |U_i|^2 = a + x_i (b + c x_i). The four sums over the strips are combinations of
  // S_k = sum x_i^k |U_i|, k = 0, 1, 2: the same midpoint rule, with a third of the
  // arithmetic per strip.
  using Pair = Eigen::Array2d;
  using PairMap = Eigen::Map<const Pair, Eigen::Aligned16>;
  const double a = v * v + w * w, b = 2.0 * (v * r - w * q), cc = r * r + q * q;
  Pair s0 = Pair::Zero(), s1 = Pair::Zero(), s2 = Pair::Zero();
  for (int k = 0; k < c.strip_pairs; ++k) {
    const std::size_t i = 2 * static_cast<std::size_t>(k);
    const PairMap x(&c.strip_x_m[i]);
    // Rounding can take |U|^2 a hair below 0 where the local cross-flow vanishes.
    const Pair speed = (x * (x * cc + b) + a).max(0.0).sqrt();
    s0 += PairMap(&c.strip_weight[i]) * speed;
    s1 += x * speed;
    s2 += PairMap(&c.strip_x2_m2[i]) * speed;
  }
  const double sum0 = s0.sum(), sum1 = s1.sum(), sum2 = s2.sum();
  f(1) -= c.strip_sway_kg_per_m * (v * sum0 + r * sum1);
  f(2) -= c.strip_heave_kg_per_m * (w * sum0 - q * sum1);
  // Moments of (0, dy, dz) applied at (x, 0, 0): M = -sum x dz, N = sum x dy.
  f(4) += c.strip_heave_kg_per_m * (w * sum1 - q * sum2);
  f(5) -= c.strip_sway_kg_per_m * (v * sum1 + r * sum2);
}

}  // namespace

ScaledCoefficients scale_coefficients(const VehicleParams& p) {
  const double half_rho = 0.5 * p.water_density_kgpm3;
  const double l = p.length_m;
  const double r2 = half_rho * l * l, r3 = r2 * l, r4 = r3 * l, r5 = r4 * l;
  const HydroDerivatives& d = p.d;
  ScaledCoefficients c{};

  c.Xvv = r2 * d.Xvv, c.Xww = r2 * d.Xww;
  c.Xvr = r3 * d.Xvr, c.Xwq = r3 * d.Xwq, c.Xvp = r3 * d.Xvp;
  c.Xqq = r4 * d.Xqq, c.Xrr = r4 * d.Xrr, c.Xpr = r4 * d.Xpr, c.Xpp = r4 * d.Xpp;

  c.Yv = r2 * d.Yv, c.Yvw = r2 * d.Yvw;
  c.Yp = r3 * d.Yp, c.Yr = r3 * d.Yr, c.Yvq = r3 * d.Yvq, c.Ywp = r3 * d.Ywp, c.Ywr = r3 * d.Ywr;
  c.Ypq = r4 * d.Ypq, c.Yqr = r4 * d.Yqr;

  c.Zw = r2 * d.Zw, c.Zvv = r2 * d.Zvv;
  c.Zq = r3 * d.Zq, c.Zvp = r3 * d.Zvp, c.Zvr = r3 * d.Zvr;
  c.Zpp = r4 * d.Zpp, c.Zpr = r4 * d.Zpr, c.Zrr = r4 * d.Zrr;

  c.Kv = r3 * d.Kv, c.Kvw = r3 * d.Kvw;
  c.Kp = r4 * d.Kp, c.Kr = r4 * d.Kr, c.Kvq = r4 * d.Kvq, c.Kwp = r4 * d.Kwp, c.Kwr = r4 * d.Kwr;
  c.Kpq = r5 * d.Kpq, c.Kqr = r5 * d.Kqr;

  c.Muw = r3 * d.Muw, c.Mvv = r3 * d.Mvv;
  c.Muq = r4 * d.Muq, c.Mvp = r4 * d.Mvp, c.Mvr = r4 * d.Mvr;
  c.Mpp = r5 * d.Mpp, c.Mpr = r5 * d.Mpr, c.Mrr = r5 * d.Mrr;

  c.Nv = r3 * d.Nv, c.Nvw = r3 * d.Nvw;
  c.Np = r4 * d.Np, c.Nr = r4 * d.Nr, c.Nvq = r4 * d.Nvq, c.Nwp = r4 * d.Nwp, c.Nwr = r4 * d.Nwr;
  c.Npq = r5 * d.Npq, c.Nqr = r5 * d.Nqr;

  c.Xrdr = r3 * d.Xrdr, c.Xqds = r3 * d.Xqds, c.Xvdr = r2 * d.Xvdr, c.Xwds = r2 * d.Xwds;
  c.Xdsds = r2 * d.Xdsds, c.Xdrdr = r2 * d.Xdrdr;
  c.Xqdsn = r3 * d.Xqdsn, c.Xwdsn = r2 * d.Xwdsn, c.Xdsdsn = r2 * d.Xdsdsn;
  c.Ydr = r2 * d.Ydr;
  c.Zds = r2 * d.Zds, c.Zqn = r3 * d.Zqn, c.Zwn = r2 * d.Zwn, c.Zdsn = r2 * d.Zdsn;
  c.Kpn = r4 * d.Kpn;
  c.Mds = r3 * d.Mds, c.Mqn = r4 * d.Mqn, c.Mwn = r3 * d.Mwn, c.Mdsn = r3 * d.Mdsn;
  c.Ndr = r3 * d.Ndr;

  // Healey's 1/2 rho L^2 Cd0 (0.012 n)^2 shared by two shafts, n = rpm 2 pi / 60.
  const double advance_m_per_rpm = p.prop_advance_m * kRadpsPerRpm;
  const double thrust_n_per_rpm2 = 0.5 * r2 * p.cd0 * advance_m_per_rpm * advance_m_per_rpm;
  assert(p.thrust_factor_port >= 0.0 && p.thrust_factor_stbd >= 0.0);
  c.thrust_factor_port = p.thrust_factor_port;
  c.thrust_factor_stbd = p.thrust_factor_stbd;
  c.thrust_port_n_per_rpm2 = thrust_n_per_rpm2 * p.thrust_factor_port;
  c.thrust_stbd_n_per_rpm2 = thrust_n_per_rpm2 * p.thrust_factor_stbd;
  c.hull_drag_n_per_mps2 = r2 * p.cd0;  // Healey's "-1" in Xprop = Cd0 (|prop| prop - 1)
  c.prop_lateral_offset_m = p.prop_lateral_offset_m;

  const double ct1 = kWashCtPerL2 * l * l;
  c.ct_per_rpm2_mps2 = ct1 * advance_m_per_rpm * advance_m_per_rpm;
  c.inv_wash_ct1_term = 1.0 / (std::sqrt(ct1 + 1.0) - 1.0);

  assert(p.cross_flow_strips >= 1 && p.cross_flow_strips <= kMaxCrossFlowStrips);
  const int strips = std::clamp(p.cross_flow_strips, 1, kMaxCrossFlowStrips);
  c.strip_pairs = (strips + 1) / 2;
  const double dx = l / strips;
  for (int i = 0; i < strips; ++i) {
    const auto k = static_cast<std::size_t>(i);
    c.strip_x_m[k] = -0.5 * l + (i + 0.5) * dx;
    c.strip_x2_m2[k] = c.strip_x_m[k] * c.strip_x_m[k];
    c.strip_weight[k] = 1.0;
  }
  c.strip_sway_kg_per_m = half_rho * p.cd_sway * p.strip_height_m * dx;
  c.strip_heave_kg_per_m = half_rho * p.cd_heave * p.strip_breadth_m * dx;
  return c;
}

Vec6 velocity_forces(const ScaledCoefficients& c, const Vec6& nu_r) {
  Vec6 f;
  velocity_terms(c, products(nu_r), f);
  return f;
}

Vec6 velocity_forces(const VehicleParams& p, const Vec6& nu_r) {
  return velocity_forces(scale_coefficients(p), nu_r);
}

Vec6 control_forces(const ScaledCoefficients& c, const Vec6& nu_r, const ActuatorState& act) {
  Vec6 f = Vec6::Zero();
  add_control_terms(c, products(nu_r), act, f);
  return f;
}

Vec6 control_forces(const VehicleParams& p, const Vec6& nu_r, const ActuatorState& act) {
  return control_forces(scale_coefficients(p), nu_r, act);
}

Vec6 cross_flow_drag(const ScaledCoefficients& c, const Vec6& nu_r) {
  Vec6 f = Vec6::Zero();
  add_cross_flow_terms(c, nu_r(1), nu_r(2), nu_r(4), nu_r(5), f);
  return f;
}

Vec6 cross_flow_drag(const VehicleParams& p, const Vec6& nu_r) {
  return cross_flow_drag(scale_coefficients(p), nu_r);
}

Vec6 hydrodynamic_forces(const ScaledCoefficients& c, const Vec6& nu_r, const ActuatorState& act) {
  const Products m = products(nu_r);
  Vec6 f;
  velocity_terms(c, m, f);
  add_control_terms(c, m, act, f);
  add_cross_flow_terms(c, m.v, m.w, m.q, m.r, f);
  return f;
}

double propeller_thrust_n(const VehicleParams& p, double rpm) {
  VehicleParams nominal = p;
  nominal.thrust_factor_port = 1.0;
  return scale_coefficients(nominal).thrust_port_n_per_rpm2 * rpm * std::fabs(rpm);
}

double propeller_wash_factor(const ScaledCoefficients& c, double rpm_abs_rpm, double u_r_mps) {
  return wash_factor(c, rpm_abs_rpm, u_r_mps);
}

double propeller_wash_factor(const VehicleParams& p, double rpm, double u_r_mps) {
  return wash_factor(scale_coefficients(p), rpm * std::fabs(rpm), u_r_mps);
}

}  // namespace auv::sim
