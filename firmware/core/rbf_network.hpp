// Gaussian radial-basis-function network with compile-time sizes (paper eq. 53).
//
//   Phi_i(x) = exp( -sum_j ((x_j - c_ij) / b_j)^2 )        basis, i = 1..kNodes
//   f_hat    = W^T Phi(x)                                   output
//   dW/dt    = gain * (Phi * signal - leakage * (W - W0))   adaptation (sigma-modification)
//
// after each adaptation step W is projected back onto the ball |W| <= weight_bound (the
// paper's assumption |W| < w0), so the weights stay bounded whatever the signal does.
// With one width b0 for every input this is exactly eq. 53; a width per input lets inputs
// of different units share one network.
//
// The weights are FineReal (real.hpp): in the fixed-point build an adaptation step
// gamma Phi e dt near convergence is ~1e-6, below one LSB of Real, so weights and increments
// are held in the finer format (float: all float, the same operations).
#pragma once

#include <array>
#include <cstddef>

#include "firmware/core/math.hpp"
#include "firmware/core/real.hpp"

namespace auv::core::inline AUV_CORE_VARIANT {

template <std::size_t kInputs, std::size_t kNodes>
class RbfNetwork {
 public:
  static_assert(kInputs > 0 && kNodes > 0, "an RBF network needs inputs and nodes");

  using Input = std::array<Real, kInputs>;
  using Basis = std::array<Real, kNodes>;
  using Weights = std::array<FineReal, kNodes>;

  struct Config {
    std::array<Input, kNodes> centres{};  ///< c_i, in the units of the inputs
    Input widths{};                       ///< b_j > 0, per input, in its units
    Real weight_bound = R(0);             ///< w0 > 0: projection radius of |W|
    Weights initial_weights{};            ///< W0 (the paper starts from zero)
  };

  RbfNetwork() = default;
  explicit RbfNetwork(const Config& config) { configure(config); }

  /// Sets the shape and resets the weights to W0.
  void configure(const Config& config) {
    config_ = config;
    for (std::size_t j = 0; j < kInputs; ++j) {
      inverse_widths_[j] = R(1) / config.widths[j];
    }
    reset();
  }

  /// Weights back to W0 (the reset path of the adaptive state).
  void reset() {
    weights_ = config_.initial_weights;
    project();
  }

  /// Phi(x), eq. 53.
  [[nodiscard]] Basis basis(const Input& x) const {
    Basis phi{};
    for (std::size_t i = 0; i < kNodes; ++i) {
      Real distance2 = R(0);
      for (std::size_t j = 0; j < kInputs; ++j) {
        const Real d = (x[j] - config_.centres[i][j]) * inverse_widths_[j];
        distance2 += d * d;
      }
      phi[i] = math::exp(-distance2);
    }
    return phi;
  }

  /// W^T Phi.
  [[nodiscard]] Real output(const Basis& phi) const {
    Real sum = R(0);
    for (std::size_t i = 0; i < kNodes; ++i) {
      sum += math::mul<Real>(weights_[i], phi[i]);
    }
    return sum;
  }

  /// One explicit-Euler step of dW/dt = gain (Phi signal - leakage (W - W0)) over dt [s],
  /// then projection onto |W| <= weight_bound.
  void adapt(const Basis& phi, Real signal, Real gain, Real leakage, Real dt_s) {
    for (std::size_t i = 0; i < kNodes; ++i) {
      const FineReal rate = math::mul<FineReal>(
          gain, math::mul<FineReal>(phi[i], signal) -
                    math::mul<FineReal>(leakage, weights_[i] - config_.initial_weights[i]));
      weights_[i] += math::mul<FineReal>(rate, dt_s);
    }
    project();
  }

  [[nodiscard]] const Weights& weights() const { return weights_; }
  [[nodiscard]] Real weight_norm() const { return math::sqrt(weight_norm2()); }
  [[nodiscard]] const Config& config() const { return config_; }

 private:
  [[nodiscard]] FineReal weight_norm2() const {
    FineReal sum = RF(0);
    for (const FineReal w : weights_) {
      sum += math::mul<FineReal>(w, w);
    }
    return sum;
  }

  void project() {
    const FineReal norm2 = weight_norm2();
    const Real bound = config_.weight_bound;
    if (bound > R(0) && norm2 > math::mul<FineReal>(bound, bound)) {
      const Real scale = bound / math::sqrt(norm2);
      for (FineReal& w : weights_) {
        w = math::mul<FineReal>(w, scale);
      }
    }
  }

  Config config_{};
  Input inverse_widths_{};
  Weights weights_{};
};

/// Centres on a regular grid: input j takes `counts[j]` values evenly spaced over
/// [lo[j], hi[j]] (one value: the midpoint); the product of the counts must equal kNodes.
/// Returns false (and leaves `centres` untouched) when it does not.
template <std::size_t kInputs, std::size_t kNodes>
[[nodiscard]] bool make_grid_centres(const std::array<Real, kInputs>& lo,
                                     const std::array<Real, kInputs>& hi,
                                     const std::array<std::size_t, kInputs>& counts,
                                     std::array<std::array<Real, kInputs>, kNodes>& centres) {
  std::size_t product = 1;
  for (const std::size_t c : counts) {
    product *= c;
  }
  if (product != kNodes) {
    return false;
  }
  for (std::size_t i = 0; i < kNodes; ++i) {
    std::size_t index = i;
    for (std::size_t j = 0; j < kInputs; ++j) {
      const std::size_t k = index % counts[j];
      index /= counts[j];
      if (counts[j] == 1) {
        centres[i][j] = R(0.5) * (lo[j] + hi[j]);
      } else {
        const Real step = (hi[j] - lo[j]) / static_cast<Real>(counts[j] - 1);
        centres[i][j] = lo[j] + step * static_cast<Real>(k);
      }
    }
  }
  return true;
}

}  // namespace auv::core::inline AUV_CORE_VARIANT
