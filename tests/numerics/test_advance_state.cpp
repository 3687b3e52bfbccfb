// The stage update of the owned particles (integration/advance_state.cpp) on SIMD packs against
// the scalar reference, one row at a time: rows of a JH-2 body whose step is elastic go through
// the pack step (materials/jh2_elastic_pack.hpp) with their velocity, energy and density, the
// others through Material::update. The pack path repeats the scalar arithmetic in its order,
// so the tolerance is zero: every field of every row must have the same bits, for 1 and 2
// threads, planar and axisymmetric (hoop terms), with bodies whose rows share a pack with
// another body, a body of another material and a nonlocal-damage body (scalar only).
#include <gtest/gtest.h>
#include <omp.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <random>

#include "../materials/material_sets.hpp"
#include "rate_probe.hpp"
#include "scenes.hpp"
#include "shard/integration/advance_state.hpp"

namespace shard {
namespace {

using namespace shard::testing;

struct Stage {
  BuiltScene b;
  ParticleStore n;  // committed state
  Rates r;
  std::vector<double> q_bar;
};

/// Three JH-2 bodies (13 × 7 particles, so packs straddle bodies), one of them with nonlocal
/// damage, and an elastic body; random committed states (intact, partly damaged and failed
/// points, tension and compression), stage densities and rates.
Stage make_stage(Geometry g) {
  const double dx = 1e-4;
  MaterialParams glass = test::glass_params();
  MaterialParams nonlocal = glass;
  nonlocal.name = "glass-nl";
  nonlocal.damage_length = 3 * dx;
  MaterialParams b4c = test::b4c_params();
  Case c = base_case(g, dx, 1e-6, {glass, nonlocal, b4c, elastic_material("el")});
  c.bodies.push_back(rectangle("g1", "soda-lime-glass", 0, 13 * dx, 0, 7 * dx));
  c.bodies.push_back(rectangle("el", "el", 14 * dx, 20 * dx, 0, 7 * dx));
  c.bodies.push_back(rectangle("b", "b4c", 21 * dx, 34 * dx, 0, 7 * dx));
  c.bodies.push_back(rectangle("g2", "glass-nl", 35 * dx, 48 * dx, 0, 7 * dx));
  Stage st{build(c), {}, {}, {}};
  ParticleStore& s = st.b.s;
  const std::size_t no = s.n_owned;
  std::mt19937_64 gen(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  auto pick = [&](double lo, double hi) { return lo + (hi - lo) * u(gen); };
  auto rate = [&]() { return u(gen) < 0.2 ? 0.0 : (u(gen) < 0.5 ? -1.0 : 1.0) * std::pow(10.0, pick(2.0, 7.0)); };
  for (std::size_t k = 0; k < no; ++k) {
    const Material& m = st.b.materials[static_cast<std::size_t>(s.body[k])];
    const MaterialParams& p = m.params();
    s.vx[k] = pick(-300, 300);
    s.vy[k] = pick(-300, 300);
    s.rho[k] = p.rho0 * (1.0 + pick(-0.04, 0.12));
    s.e[k] = pick(0.0, 1e5);
    if (p.strength != StrengthKind::jh2) continue;
    s.P[k] = pick(-2.0 * p.T, 2.0 * p.P_HEL);
    const double sig = p.sigma_HEL > 0 ? p.sigma_HEL : 1.5 * (p.HEL - p.P_HEL);
    s.sxx[k] = pick(-0.4, 0.4) * sig;
    s.syy[k] = pick(-0.4, 0.4) * sig;
    s.sxy[k] = pick(-0.3, 0.3) * sig;
    s.szz[k] = -s.sxx[k] - s.syy[k];
    const double r = u(gen);
    s.D[k] = r < 0.6 ? 0.0 : (r < 0.8 ? 1.0 : pick(0.0, 1.0));
    s.dP[k] = u(gen) < 0.5 ? 0.0 : pick(0.0, 1e8);
    s.eps_p[k] = s.D[k] > 0.0 ? pick(0.0, 0.01) : 0.0;
    s.sig_e[k] = std::sqrt(1.5 * (s.sxx[k] * s.sxx[k] + s.syy[k] * s.syy[k] + s.szz[k] * s.szz[k] +
                                  2.0 * s.sxy[k] * s.sxy[k]));
    s.sig_e_prev[k] = s.sig_e[k] * pick(0.9, 1.0);
  }
  st.n = s;  // the committed state; the stage state differs in density
  for (std::size_t k = 0; k < no; ++k) s.rho[k] *= 1.0 + pick(-1e-3, 1e-3);
  st.r.resize(no, g == Geometry::axisymmetric);
  Rates& r = st.r;
  for (std::size_t k = 0; k < no; ++k) {
    r.drho[k] = s.rho[k] * 1e5 * pick(-1, 1);
    r.ax[k] = 1e9 * pick(-1, 1);
    r.ay[k] = 1e9 * pick(-1, 1);
    r.power[k] = 1e5 * pick(-1, 1);
    r.Lxx[k] = rate();
    r.Lxy[k] = rate();
    r.Lyx[k] = rate();
    r.Lyy[k] = rate();
    if (g == Geometry::axisymmetric) {
      r.Lzz[k] = rate();
      r.hx[k] = 1e8 * pick(-1, 1);
      r.hy[k] = 1e8 * pick(-1, 1);
      r.de_hoop[k] = 1e4 * pick(-1, 1);
    }
  }
  st.q_bar.assign(no, 0.0);
  for (double& q : st.q_bar) q = u(gen) < 0.5 ? 0.0 : pick(0.0, 1e5);
  return st;
}

std::uint64_t bits(double x) { return std::bit_cast<std::uint64_t>(x); }

void expect_same_state(const ParticleStore& a, const ParticleStore& b) {
  const std::vector<double> ParticleStore::*fields[] = {
      &ParticleStore::vx,  &ParticleStore::vy,  &ParticleStore::rho,   &ParticleStore::e,
      &ParticleStore::P,   &ParticleStore::cL,  &ParticleStore::cS,    &ParticleStore::sxx,
      &ParticleStore::syy, &ParticleStore::sxy, &ParticleStore::szz,   &ParticleStore::eps_p,
      &ParticleStore::D,   &ParticleStore::dP,  &ParticleStore::sig_e, &ParticleStore::sig_e_prev,
      &ParticleStore::damage_driver};
  int f = 0;
  for (auto field : fields) {
    ASSERT_EQ((a.*field).size(), (b.*field).size()) << "field " << f;
    ASSERT_GE((a.*field).size(), a.n_owned) << "field " << f;
    for (std::size_t k = 0; k < a.n_owned; ++k)
      ASSERT_EQ(bits((a.*field)[k]), bits((b.*field)[k])) << "field " << f << ", row " << k;
    ++f;
  }
}

void check(Geometry g) {
  Stage st = make_stage(g);
  const double dt = 1e-8;
  ASSERT_TRUE(st.b.s.has_nonlocal && st.b.s.has_damage && st.b.s.has_plastic);
  ParticleStore scalar = st.b.s, packs = st.b.s, packs2 = st.b.s;
  advance_state(scalar, st.n, st.r, dt, st.b.materials, Jh2Update::explicit_lagged, &st.q_bar,
                PassWidth::scalar);
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  advance_state(packs, st.n, st.r, dt, st.b.materials, Jh2Update::explicit_lagged, &st.q_bar);
  omp_set_num_threads(2);
  advance_state(packs2, st.n, st.r, dt, st.b.materials, Jh2Update::explicit_lagged, &st.q_bar);
  omp_set_num_threads(threads);
  expect_same_state(scalar, packs);
  expect_same_state(scalar, packs2);
  // The comparison means something only if many rows took the elastic step (and many not).
  int elastic = 0, jh2 = 0;
  for (std::size_t k = 0; k < st.n.n_owned; ++k) {
    if (st.b.materials[static_cast<std::size_t>(st.n.body[k])].params().strength != StrengthKind::jh2) continue;
    ++jh2;
    if (st.n.D[k] == 0.0 && scalar.D[k] == 0.0 && scalar.eps_p[k] == st.n.eps_p[k]) ++elastic;
  }
  EXPECT_GT(elastic, jh2 / 5);
  EXPECT_LT(elastic, jh2 * 4 / 5);
}

TEST(AdvanceState, PacksMatchTheScalarRowsPlanar) { check(Geometry::planar); }

TEST(AdvanceState, PacksMatchTheScalarRowsAxisymmetric) { check(Geometry::axisymmetric); }

}  // namespace
}  // namespace shard
