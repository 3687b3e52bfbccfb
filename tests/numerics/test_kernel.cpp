// Kernels (method.md §2): normalisation, derivative and the lattice moment the pair sums
// rely on. Independent answers: ∫W dA = 1 and ∫ |W'| r dA = 2 (integration by parts of
// ∫ x·∇W dA = −2 in 2D), computed by quadrature; dW/dr against a central difference.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "shard/kernels/kernel.hpp"
#include "shard/scene/case.hpp"

namespace shard {
namespace {

class KernelTest : public ::testing::TestWithParam<KernelKind> {};

TEST_P(KernelTest, NormalisedToOne) {
  const Kernel k(GetParam(), 1.3e-4);
  // Midpoint rule in r with 20000 intervals: error O(Δr²) ≈ 1e-9.
  const int n = 20000;
  const double R = k.support(), dr = R / n;
  double sum = 0, moment = 0;
  for (int a = 0; a < n; ++a) {
    const double r = (a + 0.5) * dr;
    sum += k.value(r) * 2.0 * std::numbers::pi * r * dr;
    moment += k.abs_derivative(r) * r * 2.0 * std::numbers::pi * r * dr;
  }
  EXPECT_NEAR(sum, 1.0, 1e-7);
  EXPECT_NEAR(moment, 2.0, 1e-7);
}

TEST_P(KernelTest, DerivativeMatchesFiniteDifference) {
  const double h = 2.0;
  const Kernel k(GetParam(), h);
  for (double q = 0.05; q < 2.0; q += 0.1) {
    const double r = q * h, eps = 1e-6;
    const double fd = (k.value(r + eps) - k.value(r - eps)) / (2 * eps);
    EXPECT_LE(fd, 1e-12);  // W' <= 0
    // Central difference error O(eps² W''') ≈ 1e-12 of the scale; 1e-7 relative is safe.
    EXPECT_NEAR(-k.abs_derivative(r), fd, 1e-7 * (std::fabs(fd) + 1e-3));
  }
  EXPECT_EQ(k.value(2.0 * h), 0.0);
  EXPECT_EQ(k.abs_derivative(2.0 * h), 0.0);
}

// The gradient passes take |W'|/r in closed form (no division for the Wendland kernel): it
// must be |W'| divided by r to a few roundings (each side is a handful of rounded products,
// so 1e-14 relative), and zero at and beyond the support.
TEST_P(KernelTest, DerivativeOverRadiusIsDerivativeDividedByRadius) {
  const double h = 1.5e-4;
  const Kernel k(GetParam(), h);
  for (double q = 0.013; q < 2.0; q += 0.07) {
    const double r = q * h;
    const double expected = k.abs_derivative(r) / r;
    EXPECT_NEAR(k.abs_derivative_over_r(simd::Pack<1>(r)).v, expected, 1e-14 * expected) << "q = " << q;
  }
  EXPECT_EQ(k.abs_derivative_over_r(simd::Pack<1>(2.0 * h)).v, 0.0);
  EXPECT_EQ(k.abs_derivative_over_r(simd::Pack<1>(3.0 * h)).v, 0.0);
}

TEST_P(KernelTest, LatticeMomentNearIdentityAtDefaultSmoothingLength) {
  // Σ_j V_j ∇W ⊗ x_ij on the square lattice: the discrete version of ∫ ∇W ⊗ x dA = I that
  // every divergence and gradient in the pair sums rests on. Its error scales the long-wave
  // sound speed, so the default h/Δ must keep it well inside the 2 % arrival-time budget of
  // the plate-impact scenes: we require 0.5 % at the default (Wendland C2 at h/Δ = 1.3
  // gives −2.6 %, which is why the default is 1.5; see case.hpp).
  const double dx = 1.0, h = NumericsOptions{}.h_over_spacing;
  const Kernel k(GetParam(), h);
  double mxx = 0, mxy = 0;
  for (int a = -4; a <= 4; ++a)
    for (int b = -4; b <= 4; ++b) {
      if (a == 0 && b == 0) continue;
      const double x = a * dx, y = b * dx, r = std::hypot(x, y);
      const double wd = k.abs_derivative(r);
      mxx += dx * dx * wd * x / r * x;
      mxy += dx * dx * wd * x / r * y;
    }
  std::printf("lattice moment M_xx - 1 = %.3e (kernel %d)\n", mxx - 1.0, static_cast<int>(GetParam()));
  if (GetParam() == KernelKind::wendland_c2) {
    EXPECT_NEAR(mxx, 1.0, 5e-3);
  }
  EXPECT_NEAR(mxx, 1.0, 1e-2);
  EXPECT_NEAR(mxy, 0.0, 1e-14);
}

INSTANTIATE_TEST_SUITE_P(Kernels, KernelTest,
                         ::testing::Values(KernelKind::wendland_c2, KernelKind::cubic_spline));

}  // namespace
}  // namespace shard
