// Model structure: inertia symmetric positive definite, Coriolis does no work, restoring
// forces at known attitudes.
#include <Eigen/Eigenvalues>
#include <cmath>
#include <numbers>

#include "host_sim/plant/plant.hpp"
#include "host_sim/plant/rigid_body.hpp"

// CppUTest last: its leak-detection macros redefine new.
#include <CppUTest/TestHarness.h>

using namespace auv::sim;

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;
}

TEST_GROUP(ModelStructure) {
  VehicleParams p = nps_auv2();
};

TEST(ModelStructure, MassMatrixIsSymmetricPositiveDefinite) {
  const Plant plant(PlantConfig{});
  const Mat6& m = plant.mass_matrix();
  CHECK((m - m.transpose()).norm() < 1e-9 * m.norm());
  const Eigen::SelfAdjointEigenSolver<Mat6> eig(m);
  CHECK(eig.eigenvalues().minCoeff() > 0.0);
}

TEST(ModelStructure, AddedMassHasPublishedScaling) {
  // X_udot = -7.6e-3 * 1/2 rho L^3; N_rdot = -3.4e-3 * 1/2 rho L^5.
  const Mat6 ma = added_mass(p);
  const double half_rho = 0.5 * 1025.0;
  DOUBLES_EQUAL(7.6e-3 * half_rho * std::pow(5.3, 3), ma(0, 0), 1e-6);
  DOUBLES_EQUAL(3.4e-3 * half_rho * std::pow(5.3, 5), ma(5, 5), 1e-6);
  DOUBLES_EQUAL(-1.2e-3 * half_rho * std::pow(5.3, 4), ma(1, 5), 1e-6);
}

TEST(ModelStructure, RigidBodyMassHasCgOffsetCoupling) {
  const Mat6 m = rigid_body_mass(p);
  const double mass = 53400.0 / 9.81;
  DOUBLES_EQUAL(mass, m(0, 0), 1e-9);
  // -m S(r_G) with r_G = (0, 0, zG): element (0, 4) = m zG, (1, 3) = -m zG.
  DOUBLES_EQUAL(mass * 0.061, m(0, 4), 1e-9);
  DOUBLES_EQUAL(-mass * 0.061, m(1, 3), 1e-9);
  DOUBLES_EQUAL(13.58, m(3, 4), 1e-12);  // -Ixy with Ixy = -13.58
}

TEST(ModelStructure, CoriolisIsSkewSymmetricAndDoesNoWork) {
  const Mat6 m_rb = rigid_body_mass(p);
  const double samples[][6] = {{1.8, 0.2, -0.1, 0.05, -0.03, 0.1},
                               {-0.5, 1.0, 2.0, 0.3, 0.2, -0.4},
                               {3.0, -0.7, 0.4, -0.2, 0.15, 0.25}};
  for (const auto& s : samples) {
    const Vec6 nu = Eigen::Map<const Vec6>(s);
    const Mat6 c = rigid_body_coriolis(m_rb, nu);
    CHECK((c + c.transpose()).norm() < 1e-9);
    DOUBLES_EQUAL(0.0, nu.dot(c * nu), 1e-9 * (1.0 + (c * nu).norm()));
    CHECK((c * nu).norm() > 0.0);  // non-trivial: it is not the zero matrix
  }
}

TEST(ModelStructure, CoriolisCentripetalSurgeTermForYawAndSway) {
  // For nu = (0, v, 0, 0, 0, r): C_RB nu surge component is -m v r (centripetal).
  const Mat6 m_rb = rigid_body_mass(p);
  Vec6 nu = Vec6::Zero();
  nu(1) = 0.5;
  nu(5) = 0.2;
  const Vec6 cnu = rigid_body_coriolis(m_rb, nu) * nu;
  DOUBLES_EQUAL(-p.mass_kg() * 0.5 * 0.2, cnu(0), 1e-9);
}

TEST(ModelStructure, RestoringForcesAtKnownAttitudes) {
  const double zgw = 0.061 * 53400.0;
  Vec6 g = restoring_forces(p, 0.0, 0.0);
  CHECK(g.norm() < 1e-12);
  g = restoring_forces(p, 30 * kDeg, 0.0);  // roll 30 deg: righting moment zG W sin(phi)
  DOUBLES_EQUAL(zgw * 0.5, g(3), 1e-9);
  DOUBLES_EQUAL(0.0, g(4), 1e-12);
  CHECK(std::fabs(g(0)) + std::fabs(g(1)) + std::fabs(g(2)) < 1e-12);  // W = B
  g = restoring_forces(p, 0.0, 20 * kDeg);  // pitch 20 deg: zG W sin(theta)
  DOUBLES_EQUAL(zgw * std::sin(20 * kDeg), g(4), 1e-9);
  DOUBLES_EQUAL(0.0, g(3), 1e-12);
}

TEST(ModelStructure, HeavyVehicleSinks) {
  VehicleParams heavy = p;
  heavy.weight_n = heavy.buoyancy_n + 1000.0;
  const Vec6 g = restoring_forces(heavy, 0.0, 0.0);
  DOUBLES_EQUAL(-1000.0, g(2), 1e-9);  // on the left-hand side: net force +1000 N down
}
