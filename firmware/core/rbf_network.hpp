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
#include <cstdint>

#include "firmware/core/math.hpp"
#include "firmware/core/real.hpp"

namespace auv::core::inline AUV_CORE_VARIANT {

template <std::size_t kInputs, std::size_t kNodes>
class RbfNetwork {
 public:
  static_assert(kInputs > 0 && kNodes > 0, "an RBF network needs inputs and nodes");
  static_assert(kNodes <= 255, "grid counts are bytes");

  using Input = std::array<Real, kInputs>;
  using Basis = std::array<Real, kNodes>;
  using Weights = std::array<FineReal, kNodes>;

  struct Config {
    std::array<Input, kNodes> centres{};  ///< c_i, in the units of the inputs
    Input widths{};                       ///< b_j > 0, per input, in its units
    Real weight_bound = R(0);             ///< w0 > 0: projection radius of |W|
    Weights initial_weights{};            ///< W0 (the paper starts from zero)
    /// The centres' grid when they are one (make_grid_centres' layout: input 0 varies
    /// fastest), counts per input; all 0 or a layout the centres do not match: no grid.
    std::array<std::uint8_t, kInputs> grid_counts{};
  };

  RbfNetwork() = default;
  explicit RbfNetwork(const Config& config) { configure(config); }

  /// Sets the shape and resets the weights to W0.
  void configure(const Config& config) {
    config_ = config;
    for (std::size_t j = 0; j < kInputs; ++j) {
      inverse_widths_[j] = R(1) / config.widths[j];
    }
    // Two inputs (the diving and steering laws' networks): one input has one exp per node
    // either way, and no law has more.
    grid_ = kInputs == 2 && centres_on_grid(config);
    reset();
  }

  /// Weights back to W0 (the reset path of the adaptive state).
  void reset() {
    weights_ = config_.initial_weights;
    project(weight_norm2());
  }

  /// Phi(x), eq. 53. On a grid the Gaussian is a product over the inputs,
  /// exp(-sum_j d_j^2) = prod_j exp(-d_j^2): one exp per grid value of each input (3 + 5
  /// for a 3 x 5 grid) instead of one per node (15); the same value to rounding.
  [[nodiscard]] Basis basis(const Input& x) const {
    if constexpr (kInputs == 2) {
      if (grid_) {
        return grid_basis(x);
      }
    }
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
    // dW_i = (gain dt signal) Phi_i - (gain dt leakage) (W_i - W0_i): the step's two factors
    // once, not per node (in the fixed build gain dt first, so that neither product
    // leaves FineReal's range for a signal below 32 / (gain dt)).
    const FineReal gain_dt = math::mul<FineReal>(gain, dt_s);
    const FineReal signal_step = math::mul<FineReal>(gain_dt, signal);
    const FineReal leakage_step = math::mul<FineReal>(gain_dt, leakage);
    FineReal norm2 = RF(0);  // |W|^2 of the new weights, summed as weight_norm2() sums it
    for (std::size_t i = 0; i < kNodes; ++i) {
      weights_[i] += math::mul<FineReal>(phi[i], signal_step) -
                     math::mul<FineReal>(leakage_step, weights_[i] - config_.initial_weights[i]);
      norm2 += math::mul<FineReal>(weights_[i], weights_[i]);
    }
    project(norm2);
  }

  [[nodiscard]] const Weights& weights() const { return weights_; }
  [[nodiscard]] Real weight_norm() const { return math::sqrt(norm2_); }
  [[nodiscard]] const Config& config() const { return config_; }
  /// Whether basis() takes the grid's product form.
  [[nodiscard]] bool on_grid() const { return grid_; }

 private:
  /// The centres are config.grid_counts' grid, exactly: node i's coordinate j is the one of
  /// node k_j(i) stride_j (the node with only input j off its first value).
  [[nodiscard]] static bool centres_on_grid(const Config& c) {
    std::size_t product = 1;
    for (const std::uint8_t n : c.grid_counts) {
      product *= n;
    }
    if (product != kNodes) {
      return false;  // also when a count is 0
    }
    for (std::size_t i = 0; i < kNodes; ++i) {
      std::size_t index = i;
      std::size_t stride = 1;
      for (std::size_t j = 0; j < kInputs; ++j) {
        const std::size_t k = index % c.grid_counts[j];
        index /= c.grid_counts[j];
        if (!(c.centres[i][j] == c.centres[k * stride][j])) {
          return false;
        }
        stride *= c.grid_counts[j];
      }
    }
    return true;
  }

  /// Two inputs only (basis() calls it for those).
  [[nodiscard]] Basis grid_basis(const Input& x) const {
    // g[j][k] = exp(-((x_j - c_jk) / b_j)^2) for each grid value k of input j.
    std::array<std::array<Real, kNodes>, kInputs> g{};
    std::size_t stride = 1;
    for (std::size_t j = 0; j < kInputs; ++j) {
      for (std::size_t k = 0; k < config_.grid_counts[j]; ++k) {
        const Real d = (x[j] - config_.centres[k * stride][j]) * inverse_widths_[j];
        g[j][k] = math::exp(-(d * d));
      }
      stride *= config_.grid_counts[j];
    }
    Basis phi;  // every node is written below (value-initialised it cost ~27 instructions)
    std::size_t i = 0;
    for (std::size_t k1 = 0; k1 < config_.grid_counts[1]; ++k1) {
      for (std::size_t k0 = 0; k0 < config_.grid_counts[0]; ++k0) {
        phi[i++] = g[0][k0] * g[1][k1];
      }
    }
    return phi;
  }

  [[nodiscard]] FineReal weight_norm2() const {
    FineReal sum = RF(0);
    for (const FineReal w : weights_) {
      sum += math::mul<FineReal>(w, w);
    }
    return sum;
  }

  /// Onto |W| <= weight_bound, given |W|^2; keeps |W|^2 for weight_norm().
  void project(FineReal norm2) {
    const Real bound = config_.weight_bound;
    if (bound > R(0) && norm2 > math::mul<FineReal>(bound, bound)) {
      const Real scale = bound / math::sqrt(norm2);
      for (FineReal& w : weights_) {
        w = math::mul<FineReal>(w, scale);
      }
      norm2 = weight_norm2();
    }
    norm2_ = norm2;
  }

  Config config_{};
  Input inverse_widths_{};
  Weights weights_{};
  FineReal norm2_ = RF(0);  ///< |W|^2 of weights_
  bool grid_ = false;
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
