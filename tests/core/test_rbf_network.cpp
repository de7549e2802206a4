// RbfNetwork: basis values, output, adaptation direction, leakage, projection, grid centres.
#include <cmath>

#include "firmware/core/rbf_network.hpp"

// CppUTest last: its leak-detection macros redefine new.
#include <CppUTest/TestHarness.h>

using auv::core::R;
using auv::core::RbfNetwork;
using auv::core::Real;

namespace {
using Net1 = RbfNetwork<1, 3>;

Net1::Config three_nodes() {
  Net1::Config c;
  c.centres = {{{R(-1)}, {R(0)}, {R(1)}}};
  c.widths = {R(0.5)};
  c.weight_bound = R(10);
  return c;
}
}  // namespace

TEST_GROUP(RbfNetwork){};

TEST(RbfNetwork, BasisIsGaussianOfScaledDistance) {
  const Net1 net(three_nodes());
  const auto phi = net.basis({R(0.25)});
  // exp(-((0.25 - c) / 0.5)^2) for c = -1, 0, 1.
  DOUBLES_EQUAL(std::exp(-6.25), phi[0], 1e-6);
  DOUBLES_EQUAL(std::exp(-0.25), phi[1], 1e-6);
  DOUBLES_EQUAL(std::exp(-2.25), phi[2], 1e-6);
}

TEST(RbfNetwork, StartsAtInitialWeightsAndOutputsZero) {
  const Net1 net(three_nodes());
  DOUBLES_EQUAL(0.0, net.output(net.basis({R(0.3)})), 0.0);
  DOUBLES_EQUAL(0.0, net.weight_norm(), 0.0);
}

TEST(RbfNetwork, AdaptationMovesOutputTowardsSignalSign) {
  Net1 net(three_nodes());
  const auto phi = net.basis({R(0)});
  net.adapt(phi, R(1), R(2), R(0), R(0.1));
  // dW = gain * phi * signal * dt, so the output is gain*dt*|phi|^2 > 0.
  Real expected = 0;
  for (const Real p : phi)
    expected += R(0.2) * p * p;
  DOUBLES_EQUAL(expected, net.output(phi), 1e-6);
}

TEST(RbfNetwork, LeakagePullsWeightsBackToInitial) {
  Net1 net(three_nodes());
  const auto phi = net.basis({R(0)});
  net.adapt(phi, R(1), R(1), R(0), R(1));
  const Real before = net.weight_norm();
  const Net1::Basis zero{};
  net.adapt(zero, R(0), R(1), R(0.5), R(1));
  DOUBLES_EQUAL(0.5 * before, net.weight_norm(), 1e-6);
}

TEST(RbfNetwork, ProjectionKeepsWeightsInsideBound) {
  Net1 net(three_nodes());
  const auto phi = net.basis({R(0)});
  for (int k = 0; k < 1000; ++k)
    net.adapt(phi, R(100), R(10), R(0), R(0.1));
  DOUBLES_EQUAL(10.0, net.weight_norm(), 1e-4);
}

TEST(RbfNetwork, ResetRestoresInitialWeights) {
  Net1 net(three_nodes());
  net.adapt(net.basis({R(0)}), R(5), R(1), R(0), R(1));
  CHECK(net.weight_norm() > R(0));
  net.reset();
  DOUBLES_EQUAL(0.0, net.weight_norm(), 0.0);
}

TEST(RbfNetwork, GridCentresCoverTheBox) {
  std::array<std::array<Real, 2>, 6> centres{};
  CHECK((auv::core::make_grid_centres<2, 6>({R(0), R(-1)}, {R(2), R(1)}, {3, 2}, centres)));
  DOUBLES_EQUAL(0.0, centres[0][0], 0.0);
  DOUBLES_EQUAL(-1.0, centres[0][1], 0.0);
  DOUBLES_EQUAL(1.0, centres[1][0], 0.0);
  DOUBLES_EQUAL(2.0, centres[5][0], 0.0);
  DOUBLES_EQUAL(1.0, centres[5][1], 0.0);
  CHECK_FALSE((auv::core::make_grid_centres<2, 6>({R(0), R(0)}, {R(1), R(1)}, {2, 2}, centres)));
}
