// The radial reference (radial_reference.hpp) against exact answers, before it is used as
// the answer for Shard's axis (test_axis_release.cpp).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "axis_release.hpp"
#include "radial_reference.hpp"

namespace shard::testing {
namespace {

const RadialMaterial kElastic{};  // K = 40 GPa, G = 30 GPa, ρ0 = 2500: the tests' elastic solid

/// The lowest radial (breathing) mode of a free cylinder in plane strain: u_r = J1(k r),
/// ω = c_L k, with σ_rr(R) = 0, i.e. kR J0(kR) = 2G/(λ + 2G) J1(kR) (λ = K − 2G/3).
double breathing_root(const RadialMaterial& m) {
  const double ratio = 2 * m.G / (m.K + 4 * m.G / 3);
  auto f = [&](double x) { return x * std::cyl_bessel_j(0.0, x) - ratio * std::cyl_bessel_j(1.0, x); };
  double lo = 1.0, hi = 3.0;  // f(1) > 0 > f(3) for 0 < ratio < 1
  for (int k = 0; k < 200; ++k) {
    const double mid = 0.5 * (lo + hi);
    (f(lo) > 0) == (f(mid) > 0) ? lo = mid : hi = mid;
  }
  return 0.5 * (lo + hi);
}

/// Max error of v over the nodes after two periods, relative to the amplitude.
double breathing_error(int cells, double viscosity) {
  // A = 0.1 m/s: strains ~2e-5, so the linear answer holds to well below the discretisation
  // error, and the round-off of the cell volumes from the node radii (~1e-16 R/Δr relative)
  // stays far below the strain (at A = 1 mm/s it set an error floor near the axis).
  const double R = 0.01, A = 0.1;
  const double kR = breathing_root(kElastic), k = kR / R;
  const double cL = std::sqrt((kElastic.K + 4 * kElastic.G / 3) / kElastic.rho0);
  const double omega = cL * k, T = 2 * M_PI / omega;
  RadialOptions o;
  o.radius = R;
  o.cells = cells;
  o.viscosity_linear = viscosity;
  RadialReference ref(kElastic, o, [](double) { return 0.0; },
                      [&](double r) { return A * std::cyl_bessel_j(1.0, k * r); });
  ref.advance_to(2.0 * T);  // two periods: v = A J1(k r) again
  double err = 0;
  for (int i = 1; i <= cells; ++i) {
    const double r = R * i / cells;
    err = std::max(err, std::fabs(ref.velocity(r) - A * std::cyl_bessel_j(1.0, k * r)));
  }
  return err / A;
}

TEST(RadialReference, BreathingModeConvergesAtSecondOrder) {
  // Without viscosity the scheme is second order in space and time; the observed rate must
  // be ≈ 2 (asserted ≥ 1.8), and the finest error small.
  double prev = 0;
  for (int n : {25, 50, 100, 200, 400}) {
    const double e = breathing_error(n, 0.0);
    std::printf("breathing mode, %d cells, no viscosity: max |v − exact| / A = %.3e", n, e);
    if (prev > 0) std::printf(", order %.2f", std::log2(prev / e));
    std::printf("\n");
    if (prev > 0) {
      EXPECT_GT(std::log2(prev / e), 1.8);
    }
    prev = e;
  }
  EXPECT_LT(prev, 1e-3);
}

TEST(RadialReference, BreathingModeWithViscosityConvergesAtFirstOrder) {
  // The linear viscosity q = c1 ρ c_L Δr D_rr is a first-order term: the rate must be ≥ 0.9.
  double prev = 0;
  for (int n : {50, 100, 200, 400}) {
    const double e = breathing_error(n, 0.1);
    std::printf("breathing mode, %d cells, c1 = 0.1: max |v − exact| / A = %.3e", n, e);
    if (prev > 0) std::printf(", order %.2f", std::log2(prev / e));
    std::printf("\n");
    if (prev > 0) {
      EXPECT_GT(std::log2(prev / e), 0.9);
    }
    prev = e;
  }
}

/// The release problem of test_axis_release.cpp (taper R/4) in the reference alone: σ_rr
/// at three Lagrangian radii near the axis, at 36 times over 1.8 R/c_L, relative to P0.
struct ReleaseTrace {
  std::vector<double> s;
  double energy_error = 0;  // max |kinetic + work| / max kinetic (the initial energy is 0)
};
ReleaseTrace release_trace(int cells, double yield) {
  ReleaseSpec p;
  p.yield = yield;
  RadialMaterial m;
  m.yield = yield;
  RadialOptions o;
  o.radius = p.radius;
  o.cells = cells;
  RadialReference ref(m, o, [&](double r) { return release_pressure(p, r); },
                      [](double) { return 0.0; });
  const double cL = std::sqrt((m.K + 4 * m.G / 3) / m.rho0);
  ReleaseTrace out;
  double kmax = 0, emax = 0;
  for (int j = 1; j <= 36; ++j) {
    ref.advance_to(1.8 * p.radius / cL * j / 36);
    for (double r : {0.02, 0.125, 0.25}) out.s.push_back(ref.sigma_rr(r * p.radius) / p.P0);
    kmax = std::max(kmax, ref.kinetic());
    emax = std::max(emax, std::fabs(ref.kinetic() + ref.work()));
  }
  out.energy_error = emax / kmax;
  return out;
}

double mean_difference(const ReleaseTrace& a, const ReleaseTrace& b) {
  double d = 0;
  for (std::size_t k = 0; k < a.s.size(); ++k) d += std::fabs(a.s[k] - b.s[k]);
  return d / static_cast<double>(a.s.size());
}

TEST(RadialReference, ReleaseConvergesAndConservesEnergy) {
  // Self-convergence of the answer test_axis_release uses (2000 cells there): successive
  // differences must fall at the scheme's first order (the linear viscosity; asserted rate
  // ≥ 0.8), so the 2000-cell error is about the 2000–4000 difference (Richardson, p = 1),
  // which must be far below Shard's errors there (≥ 0.01 P0): asserted < 2e-3 P0. The
  // energy error (kinetic + stress work, which starts at 0) is O(Δt²): asserted to fall by
  // ≥ 3 per halving (observed 3.9–4.0) and below 1e-6 of the kinetic energy (observed
  // 1.0e-7 at 2000 cells).
  for (double Y : {0.0, 40e6}) {
    std::vector<ReleaseTrace> t;
    for (int n : {500, 1000, 2000, 4000}) t.push_back(release_trace(n, Y));
    double prev = 0;
    for (std::size_t k = 1; k < t.size(); ++k) {
      const double d = mean_difference(t[k], t[k - 1]);
      std::printf("release, Y = %.0f MPa, %d vs %d cells: mean |Δσ_rr| / P0 = %.2e", Y / 1e6,
                  500 << k, 500 << (k - 1), d);
      if (prev > 0) std::printf(", rate %.2f", std::log2(prev / d));
      std::printf("; energy error %.2e\n", t[k].energy_error);
      if (prev > 0) {
        EXPECT_GT(std::log2(prev / d), 0.8);
      }
      prev = d;
      EXPECT_LT(t[k].energy_error, t[k - 1].energy_error / 3);
      EXPECT_LT(t[k].energy_error, 1e-6);
    }
    EXPECT_LT(prev, 2e-3);
  }
}

}  // namespace
}  // namespace shard::testing
