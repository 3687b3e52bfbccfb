// The nonlocal average of the damage driver (interaction/nonlocal_average.hpp).
//
// Independent answers:
// 1. A normalised average reproduces a uniform field exactly, everywhere (also next to an
//    edge, where the neighbourhood is one-sided), and a linear field wherever the
//    neighbourhood is symmetric (the weight is even) — to round-off.
// 2. The weight depends on distance / ℓ, not on the spacing: the average of q = x² at an
//    interior point tends to the continuum value x0² + ℓ²/8 as the lattice is refined
//    (∫ w r³ cos²θ / ∫ w r over the disc of radius ℓ with w = (1 − r²/ℓ²)²: ℓ²/8), with the
//    error of a lattice quadrature of a C¹ integrand, falling as the spacing does.
// 3. The average stays within the body: another body's drivers do not enter it.
// 4. The sum runs in a fixed order (cells fixed in space, each by id): permuting the store's
//    rows, or making some of them halo rows, gives the owned rows the same bits.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>

#include "shard/interaction/nonlocal_average.hpp"

namespace shard {
namespace {

constexpr double kRho = 2500.0;

/// An n × m lattice of spacing dx (cell centres), planar, one body, drivers q(x, y).
template <class Q>
ParticleStore lattice(int n, int m, double dx, Q q, std::int32_t body = 0, double x0 = 0.0) {
  ParticleStore s;
  s.has_damage = true;
  s.has_deviator = true;
  s.has_plastic = true;
  s.has_nonlocal = true;
  s.resize_owned(static_cast<std::size_t>(n * m));
  std::size_t k = 0;
  for (int j = 0; j < m; ++j)
    for (int i = 0; i < n; ++i, ++k) {
      s.x[k] = x0 + (i + 0.5) * dx;
      s.y[k] = (j + 0.5) * dx;
      s.rho[k] = kRho;
      s.mass[k] = kRho * dx * dx;
      s.body[k] = body;
      s.id[k] = static_cast<std::int32_t>(k);
      s.damage_driver[k] = q(s.x[k], s.y[k]);
    }
  return s;
}

std::vector<double> averaged(const ParticleStore& s, std::vector<double> lengths) {
  NonlocalAverage nl(std::move(lengths));
  nl.rebuild(s, 0.3e-4);
  std::vector<double> q;
  nl.average(s, q);
  return q;
}

TEST(NonlocalAverage, ReproducesUniformAndLinearFields) {
  const double dx = 1e-4, l = 4.1 * dx;
  const ParticleStore u = lattice(30, 20, dx, [](double, double) { return 3.7e4; });
  const std::vector<double> qu = averaged(u, {l});
  for (std::size_t k = 0; k < u.n_owned; ++k) EXPECT_NEAR(qu[k], 3.7e4, 1e-10 * 3.7e4) << k;

  auto lin = [](double x, double y) { return 1e4 + 2e7 * x - 5e6 * y; };
  const ParticleStore s = lattice(30, 20, dx, lin);
  const std::vector<double> q = averaged(s, {l});
  int interior = 0;
  for (std::size_t k = 0; k < s.n_owned; ++k) {
    const bool inside = s.x[k] > l && s.x[k] < 30 * dx - l && s.y[k] > l && s.y[k] < 20 * dx - l;
    if (!inside) continue;
    ++interior;
    EXPECT_NEAR(q[k], lin(s.x[k], s.y[k]), 1e-10 * 1e4) << k;
  }
  EXPECT_GT(interior, 100);
}

TEST(NonlocalAverage, TendsToTheContinuumAverageAsTheLatticeIsRefined) {
  const double l = 1e-3, x0 = 2.5e-3;  // the probe point: the centre of a 5 mm square
  double previous = 0;
  for (int per : {4, 8, 16}) {  // ℓ / Δ
    const double dx = l / per;
    const int n = static_cast<int>(std::lround(5e-3 / dx));
    const ParticleStore s = lattice(n, n, dx, [](double x, double) { return x * x; });
    const std::vector<double> q = averaged(s, {l});
    // The particle nearest the centre, and the exact average about that particle.
    std::size_t c = 0;
    for (std::size_t k = 0; k < s.n_owned; ++k)
      if (std::hypot(s.x[k] - x0, s.y[k] - x0) < std::hypot(s.x[c] - x0, s.y[c] - x0)) c = k;
    const double excess = q[c] - s.x[c] * s.x[c];
    const double error = std::abs(excess - l * l / 8) / (l * l / 8);
    if (per > 4) {
      EXPECT_LT(error, 0.5 * previous) << "l/dx " << per;  // falls at least as Δ (seen 6-14x)
    }
    std::printf("l/dx %d: relative error of the x^2 excess %.3g\n", per, error);
    previous = error;
  }
  // A lattice quadrature of a C¹ integrand, at least first order in Δ/ℓ; seen 3.3e-3, 2.3e-4
  // and 3.7e-5 at ℓ/Δ = 4, 8, 16. The bound at 16 is 1/16 of the ℓ/Δ = 4 value, which
  // first order would give.
  EXPECT_LT(previous, 2e-4);
}

TEST(NonlocalAverage, StaysWithinTheBody) {
  const double dx = 1e-4;
  ParticleStore a = lattice(10, 10, dx, [](double, double) { return 1.0; }, 0);
  const ParticleStore b = lattice(10, 10, dx, [](double, double) { return 1e9; }, 1, 10 * dx);
  for (std::size_t k = 0; k < b.n_owned; ++k) {  // append body 1 beside body 0
    a.x.push_back(b.x[k]);
    a.y.push_back(b.y[k]);
    a.vx.push_back(0), a.vy.push_back(0), a.e.push_back(0), a.P.push_back(0);
    a.cL.push_back(0), a.cS.push_back(0);
    a.sxx.push_back(0), a.syy.push_back(0), a.sxy.push_back(0), a.szz.push_back(0);
    a.eps_p.push_back(0), a.D.push_back(0), a.dP.push_back(0), a.sig_e.push_back(0);
    a.sig_e_prev.push_back(0);
    a.mass.push_back(b.mass[k]);
    a.rho.push_back(b.rho[k]);
    a.damage_driver.push_back(b.damage_driver[k]);
    a.body.push_back(1);
    a.id.push_back(static_cast<std::int32_t>(100 + k));
  }
  a.n_owned = a.x.size();
  // Body 0 nonlocal with ℓ = 3 Δ, body 1 local (ℓ = 0: its rows get 0 and are not binned).
  const std::vector<double> q = averaged(a, {3 * dx, 0.0});
  for (std::size_t k = 0; k < 100; ++k) EXPECT_NEAR(q[k], 1.0, 1e-12) << k;
  for (std::size_t k = 100; k < 200; ++k) EXPECT_EQ(q[k], 0.0) << k;
}

TEST(NonlocalAverage, SameBitsWhateverTheRowOrderAndHalo) {
  const double dx = 1e-4, l = 3.3 * dx;
  auto q = [](double x, double y) { return std::sin(3e4 * x) * std::cos(2e4 * y) + 1.5; };
  const ParticleStore s = lattice(24, 16, dx, q);
  const std::vector<double> ref = averaged(s, {l});
  // The same particles with the rows reversed, and the last third as halo rows.
  ParticleStore r = s;
  std::vector<std::size_t> order(s.n_owned);
  std::iota(order.begin(), order.end(), 0);
  std::reverse(order.begin(), order.end());
  auto permute = [&](auto& v) {
    auto w = v;
    for (std::size_t k = 0; k < order.size(); ++k) w[k] = v[order[k]];
    v = w;
  };
  permute(r.x), permute(r.y), permute(r.mass), permute(r.rho), permute(r.damage_driver);
  permute(r.body), permute(r.id), permute(r.D);
  r.n_owned = 2 * s.n_owned / 3;
  const std::vector<double> got = averaged(r, {l});
  for (std::size_t k = 0; k < r.n_owned; ++k)
    EXPECT_EQ(got[k], ref[static_cast<std::size_t>(r.id[k])]) << "id " << r.id[k];
}

}  // namespace
}  // namespace shard
