// The nominal NPS AUV II data the presets use, and the propeller map built on it. The
// expected numbers are worked by hand from shared/vehicles/nps_auv2.md (rho = 1025,
// L = 5.3 m, 1/2 rho L^2 = 14396, L^3: 76300, L^4: 404387, L^5: 2143251).
#include <CppUTest/TestHarness.h>

#include <cmath>

#include "firmware/core/control/nps_auv2_nominal.hpp"
#include "firmware/core/control/propeller_map.hpp"

using auv::core::R;
using auv::core::Real;
using namespace auv::core::control;

TEST_GROUP(NpsAuv2Nominal){};

TEST(NpsAuv2Nominal, SurgeMassIsRigidMassPlusAddedMass) {
  // 53400 / 9.81 = 5443.4 kg, -X_udot = 0.0076 * 76300 = 579.9 kg.
  DOUBLES_EQUAL(6023.3, nps_auv2_nominal().surge_mass_kg, 0.5);
}

TEST(NpsAuv2Nominal, SurgeDragIsCd0TimesHalfRhoL2) {
  // -0.00385 * 14396 = -55.43 N/(m/s)^2: 179.6 N at 1.8 m/s.
  DOUBLES_EQUAL(-55.43, nps_auv2_nominal().surge_drag_n_per_mps2, 0.01);
}

TEST(NpsAuv2Nominal, PitchInertiaIncludesAddedInertia) {
  // 13587 + 0.017 * 2143251 = 50022 kg m^2, so b = 2.0e-5 (not the paper's 3.8386e-5).
  DOUBLES_EQUAL(50022.0, nps_auv2_nominal().pitch_inertia_kgm2, 2.0);
}

TEST(NpsAuv2Nominal, SternAndRudderMomentsAreNegative) {
  const NpsAuv2Nominal n = nps_auv2_nominal();
  DOUBLES_EQUAL(-3128.3, n.stern_moment_nm_per_rad_mps2, 0.5);  // -0.041 * 76300
  DOUBLES_EQUAL(-991.9, n.rudder_moment_nm_per_rad_mps2, 0.2);  // -0.013 * 76300
  DOUBLES_EQUAL(20874.0, n.yaw_inertia_kgm2, 2.0);              // 13587 + 0.0034 * L^5 term
}

TEST(NpsAuv2Nominal, RudderEffectivenessAtDesignSpeed) {
  // b_psi = N_dr u^2 / (I_z - N_rdot) = -991.9 * 3.24 / 20874 = -0.154 1/s^2 per rad.
  const NpsAuv2Nominal n = nps_auv2_nominal();
  const Real u = n.design_speed_mps;
  DOUBLES_EQUAL(-0.1540, n.rudder_moment_nm_per_rad_mps2 * u * u / n.yaw_inertia_kgm2, 2e-4);
}

TEST_GROUP(PropellerMap) {
  PropellerMap map;
  void setup() override {
    CHECK(map.configure(PropellerMapConfig::nps_auv2()) == ConfigError::kOk);
  }
};

TEST(PropellerMap, CoefficientPerPropellerIsHalfOfThePair) {
  // 14396 * 0.00385 * (0.012 * 2 pi / 60)^2 = 8.753e-5 N/rpm^2 for the pair.
  DOUBLES_EQUAL(4.376e-5, map.config().thrust_coeff_n_per_rpm2, 2e-8);
}

TEST(PropellerMap, DesignSpeedRpmBalancesTheDragAtOnePointEightMetresPerSecond) {
  // u = 0.012 n_rad in steady flight: 1.8 m/s at 1432.4 rpm, thrust = drag = 179.6 N.
  DOUBLES_EQUAL(179.6, map.total_thrust_for_rpm(R(1432.4)), 0.3);
  DOUBLES_EQUAL(1432.4, map.rpm_for_total_thrust(R(179.6)), 1.5);
}

TEST(PropellerMap, RoundTripThrustRpmThrust) {
  for (const Real thrust : {R(-400), R(-10), R(0), R(1), R(100), R(500)}) {
    DOUBLES_EQUAL(thrust, map.total_thrust_for_rpm(map.rpm_for_total_thrust(thrust)),
                  1e-3 * (1.0 + std::fabs(thrust)));
  }
}

TEST(PropellerMap, ReverseThrustGivesReverseRpm) {
  CHECK(map.rpm_for_total_thrust(R(-100)) < R(0));
  DOUBLES_EQUAL(-map.rpm_for_total_thrust(R(100)), map.rpm_for_total_thrust(R(-100)), 1e-3);
}

TEST(PropellerMap, RpmIsClampedToTheLimit) {
  // 8.753e-5 * 2450^2 = 525.4 N is the most the pair can give.
  DOUBLES_EQUAL(525.4, map.max_total_thrust_n(), 0.3);
  DOUBLES_EQUAL(2450.0, map.rpm_for_total_thrust(R(5000)), 1e-3);
  DOUBLES_EQUAL(-2450.0, map.rpm_for_total_thrust(R(-5000)), 1e-3);
  DOUBLES_EQUAL(map.max_total_thrust_n(), map.total_thrust_for_rpm(R(9000)), 1e-2);
}

TEST(PropellerMap, StockLimitGivesTheStockTopThrust) {
  PropellerMap stock;
  CHECK(stock.configure(PropellerMapConfig::nps_auv2_stock()) == ConfigError::kOk);
  DOUBLES_EQUAL(196.9, stock.max_total_thrust_n(), 0.2);  // 8.753e-5 * 1500^2
}

TEST(PropellerMap, InvalidConfigurationIsRefusedAndTheOldOneKept) {
  PropellerMapConfig bad = PropellerMapConfig::nps_auv2();
  bad.rpm_max = R(-1);
  CHECK(map.configure(bad) == ConfigError::kBadLimit);
  bad = PropellerMapConfig::nps_auv2();
  bad.count = 0;
  CHECK(map.configure(bad) == ConfigError::kBadPlantData);
  DOUBLES_EQUAL(2450.0, map.config().rpm_max, 0.0);
}

TEST(PropellerMap, NonFiniteThrustGivesZeroRpm) {
  DOUBLES_EQUAL(0.0, map.rpm_for_total_thrust(std::nanf("")), 0.0);
}

TEST(PropellerMap, UnconfiguredMapGivesZero) {
  const PropellerMap empty;
  DOUBLES_EQUAL(0.0, empty.rpm_for_total_thrust(R(100)), 0.0);
  DOUBLES_EQUAL(0.0, empty.total_thrust_for_rpm(R(100)), 0.0);
}
