// Axisymmetric homologous expansion v_y = α y, v_x = 0 (method.md §4): the exact answer is
// dρ/dt / ρ = −(∂v_y/∂y + v_y/y) = −2α and D_θθ = v_y/y = α for every particle — including
// the ones next to the axis, where the axis ghosts (v_y → −v_y) continue the linear field.
//
// The in-plane divergence is a lattice sum: for a linear field both reconstructions give
// Σ_j A_j |W'| (v_j − v_i)·n = α M_yy, with M = Σ_j A_j ∇W ⊗ x_ij the lattice moment
// (= I in the continuum). So the discrete answer is −α (1 + M_yy) exactly; M_yy is
// computed here independently from the kernel on the bare lattice, and |M_yy − 1| < 1 %
// (test_kernel) bounds the error against the continuum −2α.
// The deviator's L (numerics.deviator_rate = "gradient", the default) is the corrected
// gradient, exact for a linear field: L_yy = α to round-off; with "contact" it is the lattice
// sum α M_yy.
#include <gtest/gtest.h>

#include <cmath>
#include <tuple>

#include "rate_probe.hpp"
#include "scenes.hpp"

namespace shard {
namespace {

using namespace shard::testing;

constexpr double kDx = 1e-4;

double lattice_moment_yy(const Kernel& k, double dx) {
  double m = 0;
  for (int a = -4; a <= 4; ++a)
    for (int b = -4; b <= 4; ++b) {
      if (a == 0 && b == 0) continue;
      const double x = a * dx, y = b * dx, r = std::hypot(x, y);
      m += dx * dx * k.abs_derivative(r) * y / r * y;
    }
  return m;
}

class Homologous
    : public ::testing::TestWithParam<std::tuple<Reconstruction, DeviatorRate>> {};

TEST_P(Homologous, DensityRateAndHoopStrainExactForEveryInteriorParticle) {
  Case c = base_case(Geometry::axisymmetric, kDx, 1e-6, {elastic_material()});
  c.numerics.reconstruction = std::get<0>(GetParam());
  c.numerics.deviator_rate = std::get<1>(GetParam());
  const bool corrected = c.numerics.deviator_rate == DeviatorRate::gradient;
  const double R = 12 * kDx;
  c.bodies.push_back(rectangle("rod", "elastic", 0, 30 * kDx, 0, R));
  BuiltScene b = build(c);
  const double alpha = 1e4;  // 1/s
  for (std::size_t k = 0; k < b.s.n_owned; ++k) b.s.vy[k] = alpha * b.s.y[k];
  const Rates r = evaluate(b);
  const Kernel kern(c.numerics.kernel, c.numerics.h_over_spacing * kDx);
  const double myy = lattice_moment_yy(kern, kDx);
  std::printf("lattice moment M_yy = %.6f\n", myy);
  std::size_t checked = 0, next_to_axis = 0;
  for (std::size_t k = 0; k < b.s.n_owned; ++k) {
    const double x = b.s.x[k], y = b.s.y[k];
    if (x < 3 * kDx || x > 27 * kDx || y > R - 3 * kDx) continue;  // free surfaces only
    ++checked;
    if (y < kDx) ++next_to_axis;
    const double rate = r.drho[k] / b.s.rho[k];
    // Round-off of ~20 terms of size α: 1e-10 α.
    ASSERT_NEAR(rate, -alpha * (1.0 + myy), 1e-10 * alpha) << "y/Δ = " << y / kDx;
    ASSERT_NEAR(rate, -2.0 * alpha, 1e-2 * alpha);
    ASSERT_NEAR(r.Lzz[k], alpha, 1e-12 * alpha);
    ASSERT_NEAR(r.Lyy[k], corrected ? alpha : alpha * myy, 1e-10 * alpha);
    ASSERT_NEAR(r.Lxx[k], 0.0, 1e-10 * alpha);
    ASSERT_NEAR(r.ax[k], 0.0, 1e-6);  // no stress, no force
  }
  EXPECT_GT(checked, 100u);
  EXPECT_GT(next_to_axis, 10u);
}

INSTANTIATE_TEST_SUITE_P(Reconstructions, Homologous,
                         ::testing::Combine(::testing::Values(Reconstruction::first_order,
                                                              Reconstruction::muscl),
                                            ::testing::Values(DeviatorRate::gradient,
                                                              DeviatorRate::contact)));

}  // namespace
}  // namespace shard
