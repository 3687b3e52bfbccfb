#pragma once
// 2D smoothing kernels (method.md §2). Both have compact support r < 2h. The kernel is a
// value type selected at input time. value() and abs_derivative() are templates on the
// number type so the SIMD pair kernels evaluate them lane-wise (simd/pack.hpp); the kind is
// a uniform branch, taken the same way by every lane.
#include <cmath>
#include <numbers>

#include "shard/kernels/kernel_kind.hpp"
#include "shard/simd/pack.hpp"

namespace shard {

class Kernel {
 public:
  Kernel(KernelKind kind, double h) : kind_(kind), h_(h) {
    const double pi = std::numbers::pi;
    // Normalisations for ∫ W dA = 1 in 2D.
    norm_ = kind == KernelKind::wendland_c2 ? 7.0 / (4.0 * pi * h * h)
                                            : 10.0 / (7.0 * pi * h * h);
    inv_h_ = 1.0 / h;
    dnorm_ = norm_ * inv_h_;
  }

  KernelKind kind() const { return kind_; }
  double h() const { return h_; }
  double support() const { return 2.0 * h_; }

  /// W(r, h).
  double value(double r) const { return value(simd::Pack<1>(r)).v; }
  template <class R>
  SHARD_INLINE R value(R r) const {
    const R q = r * R(inv_h_);
    if (kind_ == KernelKind::wendland_c2) {
      // W = 7/(4π h²) (1 − q/2)⁴ (1 + 2q)
      const R a = simd::fma(R(-0.5), q, R(1.0));
      return select(q < R(2.0), R(norm_) * a * a * a * a * (R(1.0) + R(2.0) * q), R(0.0));
    }
    // Cubic spline (Monaghan & Lattanzio 1985), 2D normalisation 10/(7π h²).
    const R b = R(2.0) - q;
    const R inner = R(norm_) * (R(1.0) - R(1.5) * q * q + R(0.75) * q * q * q);
    const R outer = R(norm_) * R(0.25) * b * b * b;
    return select(q < R(1.0), inner, select(q < R(2.0), outer, R(0.0)));
  }

  /// |dW/dr| ≥ 0 (method.md §1: ∇_i W_ij = |W'| n points from i toward j).
  double abs_derivative(double r) const { return abs_derivative(simd::Pack<1>(r)).v; }
  template <class R>
  SHARD_INLINE R abs_derivative(R r) const {
    const R q = r * R(inv_h_);
    if (kind_ == KernelKind::wendland_c2) {
      // d/dq[(1 − q/2)⁴(1 + 2q)] = −5 q (1 − q/2)³
      const R a = simd::fma(R(-0.5), q, R(1.0));
      return select(q < R(2.0), R(dnorm_) * R(5.0) * q * a * a * a, R(0.0));
    }
    const R b = R(2.0) - q;
    const R inner = R(dnorm_) * (R(3.0) * q - R(2.25) * q * q);
    const R outer = R(dnorm_) * R(0.75) * b * b;
    return select(q < R(1.0), inner, select(q < R(2.0), outer, R(0.0)));
  }

  /// |dW/dr| / r, the factor of the pair vector in ∇W (the gradient sums). For the Wendland
  /// kernel q/r = 1/h cancels the division: 5 (norm/h²) (1 − q/2)³.
  template <class R>
  SHARD_INLINE R abs_derivative_over_r(R r) const {
    if (kind_ == KernelKind::wendland_c2) {
      const R q = r * R(inv_h_);
      const R a = simd::fma(R(-0.5), q, R(1.0));
      return select(q < R(2.0), R(5.0 * dnorm_ * inv_h_) * a * a * a, R(0.0));
    }
    return abs_derivative(r) / r;
  }

 private:
  KernelKind kind_;
  double h_;
  double norm_;
  double inv_h_;
  double dnorm_;  // norm_/h, for dW/dr
};

}  // namespace shard
