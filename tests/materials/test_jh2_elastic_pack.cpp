// The elastic JH-2 step on SIMD packs (jh2_elastic_pack.hpp) against Material::update, lane by
// lane. The pack step is the scalar update's arithmetic in the same order, so the tolerance is
// zero: every lane it reports elastic must hold the bits of Material::update (S, P, σ_e, and
// D, ΔP, ε_p kept), and its sound speeds the bits of Material::longitudinal_speed and
// shear_speed. Random states cover intact and damaged points, compression and tension (P* + T*
// below zero), trials inside and beyond the intact surface, spin and none, rates below and
// above ε̇0; a lane left to the scalar update must be one whose step is not elastic.
#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <random>
#include <vector>

#include "material_sets.hpp"
#include "shard/materials/deviator.hpp"
#include "shard/materials/jaumann.hpp"
#include "shard/materials/jh2_elastic_pack.hpp"
#include "shard/materials/material.hpp"

namespace shard {
namespace {

using test::GPa;
constexpr int W = simd::kWidth;
using Lanes = simd::Pack<W>;

std::uint64_t bits(double x) { return std::bit_cast<std::uint64_t>(x); }

struct Tally {
  int elastic = 0, scalar = 0;
};

// One random state per lane, the pack step, and the scalar update of each lane.
Tally compare(const Material& m, std::mt19937_64& rng, int packs) {
  const MaterialParams& p = m.params();
  const Jh2ElasticPack* pack = m.elastic_pack();
  EXPECT_NE(pack, nullptr);
  if (!pack) return {};
  std::uniform_real_distribution<double> u(0.0, 1.0);
  auto pick = [&](double lo, double hi) { return lo + (hi - lo) * u(rng); };
  auto rate = [&]() {  // 0, or ±10^[2, 7] 1/s
    if (u(rng) < 0.2) return 0.0;
    return (u(rng) < 0.5 ? -1.0 : 1.0) * std::pow(10.0, pick(2.0, 7.0));
  };
  const double dt = 1e-8;
  const double sHEL = p.sigma_HEL;
  Tally t;
  for (int q = 0; q < packs; ++q) {
    alignas(64) double a[13][W];
    std::vector<PointState> old(W);
    std::vector<StrainRate> d(W);
    for (int l = 0; l < W; ++l) {
      PointState& o = old[static_cast<std::size_t>(l)];
      o.rho = p.rho0 * (1.0 + pick(-0.05, 0.15));
      o.e = pick(0.0, 1e5);
      o.P = pick(-2.0 * p.T, 2.0 * p.P_HEL);
      const double sx = pick(-0.4, 0.4) * sHEL, sy = pick(-0.4, 0.4) * sHEL;
      o.S = {sx, sy, pick(-0.3, 0.3) * sHEL, -sx - sy};
      const double r = u(rng);
      o.D = r < 0.6 ? 0.0 : (r < 0.8 ? 1.0 : pick(0.0, 1.0));
      o.dP = u(rng) < 0.5 ? 0.0 : pick(0.0, 0.1 * GPa);
      o.eps_p = o.D > 0.0 ? pick(0.0, 0.01) : 0.0;
      o.sig_e = equivalent_stress(o.S);
      o.sig_e_prev = o.sig_e * pick(0.9, 1.0);
      StrainRate& s = d[static_cast<std::size_t>(l)];
      s = {rate(), rate(), rate(), rate(), u(rng) < 0.3 ? 0.0 : rate()};
      const double v[13] = {o.S.xx, o.S.yy, o.S.xy, o.S.zz, o.P,  o.D,  o.dP,
                            o.sig_e, s.xx,  s.yy,   s.xy,   s.zz, s.spin};
      for (int f = 0; f < 13; ++f) a[f][l] = v[f];
    }
    alignas(64) double rho_new[W], e_new[W];
    for (int l = 0; l < W; ++l) {
      rho_new[l] = p.rho0 * (1.0 + pick(-0.05, 0.15));
      e_new[l] = pick(0.0, 1e5);
    }
    auto ld = [&](int f) { return Lanes::load(a[f]); };
    Jh2Lanes<W> x{ld(0), ld(1), ld(2), ld(3), ld(4), ld(5), ld(6), ld(7)};
    const StrainRateLanes<W> dl{ld(8), ld(9), ld(10), ld(11), ld(12)};
    const Lanes rho = Lanes::load(rho_new);
    const int elastic = pack->step(x, dl, dt, rho).bits();
    Lanes cL, cS;
    pack->speeds(rho, cL, cS);

    for (int l = 0; l < W; ++l) {
      const PointState& o = old[static_cast<std::size_t>(l)];
      PointState out;
      m.update(o, d[static_cast<std::size_t>(l)], dt, rho_new[l], e_new[l],
               Jh2Update::explicit_lagged, out);
      EXPECT_EQ(bits(cL.lane(l)), bits(m.longitudinal_speed(rho_new[l], e_new[l])));
      EXPECT_EQ(bits(cS.lane(l)), bits(m.shear_speed(rho_new[l])));
      if (elastic >> l & 1) {
        ++t.elastic;
        EXPECT_EQ(bits(x.sxx.lane(l)), bits(out.S.xx)) << "lane " << l << " pack " << q;
        EXPECT_EQ(bits(x.syy.lane(l)), bits(out.S.yy)) << "lane " << l << " pack " << q;
        EXPECT_EQ(bits(x.sxy.lane(l)), bits(out.S.xy)) << "lane " << l << " pack " << q;
        EXPECT_EQ(bits(x.szz.lane(l)), bits(out.S.zz)) << "lane " << l << " pack " << q;
        EXPECT_EQ(bits(x.P.lane(l)), bits(out.P)) << "lane " << l << " pack " << q;
        EXPECT_EQ(bits(x.sig_e.lane(l)), bits(out.sig_e)) << "lane " << l << " pack " << q;
        // what the driver keeps or sets for an elastic lane (Jh2ElasticPack::step)
        EXPECT_EQ(bits(out.D), bits(o.D));
        EXPECT_EQ(bits(out.dP), bits(o.dP));
        EXPECT_EQ(bits(out.eps_p), bits(o.eps_p + 0.0));
        EXPECT_EQ(bits(out.sig_e_prev), bits(o.sig_e));
        EXPECT_EQ(out.damage_driver, 0.0);
      } else {
        ++t.scalar;
        // Left to the scalar update: the step must not be the elastic one of an intact point
        // (damaged before or after, plastic strain, or a returned deviator).
        const Deviator trial = jaumann_rotate(elastic_trial(o.S, d[static_cast<std::size_t>(l)], p.G, dt),
                                              d[static_cast<std::size_t>(l)].spin, dt);
        const bool intact_elastic = o.D == 0.0 && out.D == 0.0 && out.eps_p == o.eps_p &&
                                    out.S.xx == trial.xx && out.S.yy == trial.yy &&
                                    out.S.xy == trial.xy && out.S.zz == trial.zz &&
                                    o.P / p.P_HEL + p.T / p.P_HEL > 0.0;
        EXPECT_FALSE(intact_elastic) << "lane " << l << " pack " << q << " could take the pack step";
      }
    }
  }
  return t;
}

void check(MaterialParams p, std::uint64_t seed) {
  const Material m(p);
  std::mt19937_64 rng(seed);
  const Tally t = compare(m, rng, 4000);
  // Both paths must be exercised, or the comparison above proves nothing.
  EXPECT_GT(t.elastic, 4000 * W / 10);
  EXPECT_GT(t.scalar, 4000 * W / 10);
}

TEST(Jh2ElasticPack, GlassLanesMatchMaterialUpdate) { check(test::glass_params(), 1); }

TEST(Jh2ElasticPack, B4cLanesMatchMaterialUpdate) { check(test::b4c_params(), 2); }

TEST(Jh2ElasticPack, OptionsLanesMatchMaterialUpdate) {
  MaterialParams p = test::glass_params();
  p.bulking_in_tension = true;   // ΔP on both branches of the EOS
  p.damage_rate_limit = 1e6;     // a rate-limited body's intact step is the same
  check(p, 3);
  MaterialParams q = test::b4c_params();
  q.T = 0.0;  // no tensile floor in the EOS or the strength
  check(q, 4);
}

TEST(Jh2ElasticPack, OnlyLocalJh2WithPolynomialEos) {
  MaterialParams nonlocal = test::glass_params();
  nonlocal.damage_length = 1e-3;  // the update needs the averaged driver: scalar path
  EXPECT_EQ(Material(nonlocal).elastic_pack(), nullptr);
  MaterialParams mg = test::glass_params();
  mg.eos = EosKind::mie_gruneisen;
  mg.c0 = 5000;
  mg.s = 1.2;
  EXPECT_EQ(Material(mg).elastic_pack(), nullptr);
  EXPECT_NE(Material(test::glass_params()).elastic_pack(), nullptr);
}

}  // namespace
}  // namespace shard
