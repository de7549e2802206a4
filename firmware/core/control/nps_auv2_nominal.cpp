// Nominal NPS AUV II coefficients from the published prime derivatives.
#include "firmware/core/control/nps_auv2_nominal.hpp"

#include "firmware/core/math.hpp"

namespace auv::core::inline AUV_CORE_VARIANT::control {

NpsAuv2Nominal nps_auv2_nominal() {
  // The float build computes exactly the chain of float operations written here; the
  // fixed-point build takes each product or quotient into the format of its result
  // (math::mul / math::div): 1/2 rho L^3..5 reach 2e6, Cd0 and the prime derivatives are
  // 1e-3..1e-2, which Real would hold to 1e-3 only.
  const Real rho_kg_m3 = R(1025);
  const Real length_m = R(5.3);
  const LargeReal weight_n = RL(53400);
  const Real mass_kg = math::div<Real>(weight_n, R(9.81));
  const Real iy_kgm2 = R(13587);
  const Real iz_kgm2 = R(13587);
  const SmallReal zg_m = RS(0.061);

  // 1/2 rho L^k, computed in steps so that no single literal is huge.
  const Real half_rho = R(0.5) * rho_kg_m3;
  const Real l2 = length_m * length_m;
  const Real l3 = l2 * length_m;
  const Real q2 = half_rho * l2;
  const LargeReal q3 = math::mul<LargeReal>(half_rho, l3);
  const LargeReal q4 = math::mul<LargeReal>(q3, length_m);
  const LargeReal q5 = math::mul<LargeReal>(q4, length_m);

  // Healey's propulsion: X = 1/2 rho L^2 Cd0 ((0.012 n_rad)^2 - u^2), n_rad = n_rpm 2 pi / 60.
  const SmallReal cd0 = RS(0.00385);
  const SmallReal rad_per_rpm = math::div<SmallReal>(math::kTwoPi, R(60));
  const SmallReal advance = math::mul<SmallReal>(RS(0.012), rad_per_rpm);

  NpsAuv2Nominal n{};
  n.design_speed_mps = R(1.8);
  n.surge_mass_kg = mass_kg - math::mul<Real>(RS(-7.6e-3), q3);
  n.surge_drag_n_per_mps2 = math::mul<Real>(-q2, cd0);
  n.thrust_coeff_total_n_per_rpm2 =
      math::mul<SmallReal>(math::mul<SmallReal>(math::mul<Real>(q2, cd0), advance), advance);
  n.fin_drag_n_per_mps2_rad2 = math::mul<Real>(RS(-1.0e-2), q2);
  n.pitch_inertia_kgm2 = LargeReal(iy_kgm2) - math::mul<LargeReal>(RS(-1.7e-2), q5);
  n.pitch_damping_nms_per_mps = math::mul<LargeReal>(RS(-6.8e-2), q4);
  n.stern_moment_nm_per_rad_mps2 = math::mul<Real>(RS(-4.1e-2), q3);
  n.restoring_moment_nm = math::mul<Real>(zg_m, weight_n);
  n.yaw_inertia_kgm2 = LargeReal(iz_kgm2) - math::mul<LargeReal>(RS(-3.4e-3), q5);
  n.yaw_damping_nms_per_mps = math::mul<Real>(RS(-1.6e-2), q4);
  n.rudder_moment_nm_per_rad_mps2 = math::mul<Real>(RS(-1.3e-2), q3);
  return n;
}

}  // namespace auv::core::inline AUV_CORE_VARIANT::control
