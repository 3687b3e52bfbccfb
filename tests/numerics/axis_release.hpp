#pragma once
// A pressurised cylinder released at its surface, in Shard and in the radial reference
// (radial_reference.hpp): the harness of test_axis_release.cpp.
//
// A long solid cylinder of radius R (axially uniform: plane strain, ε_xx = 0) starts at rest
// under a hydrostatic pressure P(r) = P0 inside r ≤ R − w, falling to zero at r = R as
// cos²(π/2 (r − R + w)/w) (w = 0: a uniform P0, a sharp release). The surface is free, so at
// t = 0 a release wave runs inwards; converging, it grows as (R/r)^½ and turns to radial
// tension at and after its arrival at the axis (t ≈ R/c_L). For w = 0 the release is a step
// and the continuum answer is unbounded at the axis at t = R/c_L (for a pressurised disc in
// an unbounded acoustic medium the axis pressure is P0 (1 − c t/√(c²t² − R²)) for t > R/c),
// so its peak is set by how sharp the front is: a numerical answer grows with resolution. A taper of width w
// makes the answer finite, and both solvers must converge to it.
//
// Shard's scene: an axisymmetric slab `slab_rows` particles long in x between two symmetry
// planes (walls with `tension = true`: exact mirrors, so the slab is axially uniform), of
// radius R, the axis at y = 0. The state is set on the particles after the build: density
// ρ0 (1 + P/K) (the linear EOS), pressure P, ring mass scaled with the density (so the
// particle volume stays Δ² per radian and the lattice fills the cylinder).
#include <algorithm>
#include <cmath>
#include <vector>

#include "radial_reference.hpp"
#include "scenes.hpp"
#include "shard/simulation/simulation.hpp"

namespace shard::testing {

struct ReleaseSpec {
  int particles = 20;      // across R
  double radius = 0.01;    // m
  double P0 = 100e6;       // Pa
  double taper = 0.25;     // w / R
  double yield = 0;        // von Mises Y; 0 = elastic
  int slab_rows = 4;
  double t_end = 1.8;      // in R / c_L
  int samples = 36;        // times sampled in (0, t_end]
  double near_axis = 0.25; // compared particles: y < near_axis · R
  int reference_cells = 4000;
};

/// Errors of Shard against the reference over the sampled times and the particles within
/// near_axis · R of the axis (every slab row), relative to P0 (stress) and to P0/(ρ0 c_L)
/// (velocity); and the axis peaks.
struct ReleaseResult {
  double max_rr = 0, max_tt = 0, max_v = 0;  // max |Shard − reference|
  double l1_rr = 0, l1_tt = 0, l1_v = 0;     // mean |Shard − reference|
  double l1_first_rr = 0;  // mean |Δσ_rr| over the first row only (the particles nearest the axis)
  double l1_all_rr = 0;    // mean |Δσ_rr| over every particle of the cylinder
  double peak_shard = 0, peak_ref = 0;       // largest σ_rr (tension) of the first row / P0
  double t_peak_shard = 0, t_peak_ref = 0;   // when, in R/c_L
  double roundness = 0;  // max over time of (max − min) of σ_rr over the slab's rows, / P0
};

inline double release_pressure(const ReleaseSpec& p, double r) {
  const double w = p.taper * p.radius, r0 = p.radius - w;
  if (w <= 0 || r <= r0) return p.P0;
  if (r >= p.radius) return 0.0;
  const double c = std::cos(0.5 * M_PI * (r - r0) / w);
  return p.P0 * c * c;
}

inline MaterialParams release_material(const ReleaseSpec& p) {
  MaterialParams m = elastic_material(p.yield > 0 ? "epp" : "elastic");
  if (p.yield > 0) {
    m.strength = StrengthKind::von_mises;
    m.yield = p.yield;
  }
  return m;
}

inline ReleaseResult run_release(const ReleaseSpec& p) {
  const MaterialParams m = release_material(p);
  const double R = p.radius, dx = R / p.particles;
  const double cL = std::sqrt((m.K + 4.0 / 3.0 * m.G) / m.rho0);
  const double L = p.slab_rows * dx;
  Case c = base_case(Geometry::axisymmetric, dx, 1.0, {m});
  c.bodies.push_back(rectangle("cylinder", m.name, 0, L, 0, R));
  c.walls.push_back(wall(Vec2(1, 0), Vec2(0, 0), true, true));
  c.walls.push_back(wall(Vec2(-1, 0), Vec2(L, 0), true, true));
  Simulation sim(c);
  ParticleStore& s = sim.particles_mutable();
  for (std::size_t k = 0; k < s.n_owned; ++k) {
    const double P = release_pressure(p, s.y[k]);
    const double scale = 1.0 + P / m.K;
    s.P[k] = P;
    s.rho[k] = m.rho0 * scale;
    s.mass[k] *= scale;
  }
  const std::vector<double> y0(s.y.begin(), s.y.begin() + static_cast<std::ptrdiff_t>(s.n_owned));

  RadialMaterial rm{m.rho0, m.K, m.G, p.yield};
  RadialOptions ro;
  ro.radius = R;
  ro.cells = p.reference_cells;
  RadialReference ref(rm, ro, [&](double r) { return release_pressure(p, r); },
                      [](double) { return 0.0; });

  ReleaseResult out;
  const double vscale = p.P0 / (m.rho0 * cL);
  double n = 0, n_first = 0, n_all = 0;
  for (int j = 1; j <= p.samples; ++j) {
    const double t = p.t_end * R / cL * j / p.samples;
    while (sim.time() < t * (1 - 1e-12)) sim.advance(t - sim.time());
    ref.advance_to(t);
    // σ_rr of the first row (the particles nearest the axis), max − min over the slab rows.
    double lo = 1e300, hi = -1e300;
    for (std::size_t k = 0; k < s.n_owned; ++k) {
      const double r0 = y0[k];
      if (r0 < dx) {
        const double srr = -s.P[k] + s.syy[k];
        lo = std::min(lo, srr);
        hi = std::max(hi, srr);
      }
      const double drr = std::fabs(-s.P[k] + s.syy[k] - ref.sigma_rr(r0)) / p.P0;
      out.l1_all_rr += drr;
      n_all += 1;
      if (r0 < dx) {
        out.l1_first_rr += drr;
        n_first += 1;
      }
      if (r0 >= p.near_axis * R) continue;
      const double dtt = std::fabs(-s.P[k] + s.szz[k] - ref.sigma_tt(r0)) / p.P0;
      const double dv = std::fabs(s.vy[k] - ref.velocity(r0)) / vscale;
      out.max_rr = std::max(out.max_rr, drr);
      out.max_tt = std::max(out.max_tt, dtt);
      out.max_v = std::max(out.max_v, dv);
      out.l1_rr += drr;
      out.l1_tt += dtt;
      out.l1_v += dv;
      n += 1;
    }
    out.roundness = std::max(out.roundness, (hi - lo) / p.P0);
    const double mean_first = 0.5 * (lo + hi);
    if (mean_first / p.P0 > out.peak_shard) {
      out.peak_shard = mean_first / p.P0;
      out.t_peak_shard = t * cL / R;
    }
    const double ref_first = ref.sigma_rr(0.5 * dx) / p.P0;
    if (ref_first > out.peak_ref) {
      out.peak_ref = ref_first;
      out.t_peak_ref = t * cL / R;
    }
  }
  out.l1_rr /= n;
  out.l1_first_rr /= n_first;
  out.l1_all_rr /= n_all;
  out.l1_tt /= n;
  out.l1_v /= n;
  return out;
}

}  // namespace shard::testing
