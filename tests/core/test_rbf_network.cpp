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

namespace {
using Net2 = RbfNetwork<2, 15>;

/// A 3 x 5 grid network (the diving and steering laws' shape) with weights 1 .. 15.
Net2::Config grid_network() {
  Net2::Config c;
  CHECK((auv::core::make_grid_centres<2, 15>({R(-0.3), R(-1)}, {R(0.3), R(1)}, {3, 5}, c.centres)));
  c.grid_counts = {3, 5};
  c.widths = {R(0.2), R(0.5)};
  c.weight_bound = R(1000);
  for (std::size_t i = 0; i < 15; ++i) {
    c.initial_weights[i] = static_cast<Real>(i + 1);
  }
  return c;
}
}  // namespace

TEST(RbfNetwork, AGridBasisIsTheProductFormOfTheSameGaussians) {
  // The same centres once declared a grid and once not: the product of per-input
  // Gaussians equals exp of the summed distance to float rounding, at every node.
  const Net2 grid(grid_network());
  Net2::Config plain_config = grid_network();
  plain_config.grid_counts = {};
  const Net2 plain(plain_config);
  CHECK_TRUE(grid.on_grid());
  CHECK_FALSE(plain.on_grid());
  for (const auto& x : {Net2::Input{R(0), R(0)}, Net2::Input{R(0.17), R(-0.61)},
                        Net2::Input{R(-0.5), R(1.3)}, Net2::Input{R(0.31), R(0.02)}}) {
    const auto a = grid.basis(x);
    const auto b = plain.basis(x);
    for (std::size_t i = 0; i < 15; ++i) {
      DOUBLES_EQUAL(b[i], a[i], 1e-6 * b[i] + 1e-30);
    }
    DOUBLES_EQUAL(plain.output(b), grid.output(a), 1e-5 * plain.output(b));
  }
}

TEST(RbfNetwork, CentresThatAreNotTheDeclaredGridTakeTheGeneralForm) {
  Net2::Config moved = grid_network();
  moved.centres[7][1] = moved.centres[7][1] + R(0.01);  // one node off its grid line
  CHECK_FALSE(Net2(moved).on_grid());
  Net2::Config wrong_counts = grid_network();
  wrong_counts.grid_counts = {5, 3};  // 15 nodes, but not this layout
  CHECK_FALSE(Net2(wrong_counts).on_grid());
  Net2::Config short_counts = grid_network();
  short_counts.grid_counts = {3, 4};
  CHECK_FALSE(Net2(short_counts).on_grid());
}

TEST(RbfNetwork, TheKeptNormIsTheWeightsNormAfterAdaptationAndProjection) {
  Net2 net(grid_network());
  const auto phi = net.basis({R(0.1), R(0.2)});
  for (int k = 0; k < 50; ++k) {
    net.adapt(phi, R(3), R(2), R(0.1), R(0.1));
    double sum = 0.0;
    for (const Real w : net.weights()) {
      sum += static_cast<double>(w) * static_cast<double>(w);
    }
    DOUBLES_EQUAL(std::sqrt(sum), net.weight_norm(), 1e-4 * std::sqrt(sum));
  }
  Net2::Config tight = grid_network();
  tight.weight_bound = R(5);  // W0 alone is |(1 .. 15)| = 35: projected at once
  Net2 bounded(tight);
  DOUBLES_EQUAL(5.0, bounded.weight_norm(), 1e-5);
  bounded.adapt(phi, R(100), R(10), R(0), R(0.1));
  DOUBLES_EQUAL(5.0, bounded.weight_norm(), 1e-4);
}
