// JH-2 inputs and the optional damage-rate limit (jh2_strength.hpp), on one material point in
// uniaxial strain (material_point.hpp), explicit and iterative, against histories computed by
// hand from method.md §7:
//   - D1 = 0 fails the point completely in the step it deforms plastically (instantaneous
//     failure), after which σ_e follows the fractured surface σ_f(P); B = 0 leaves it no
//     strength at all;
//   - with D1 > 0, every step satisfies step 7, ΔD = Δε_p/ε_p^f(P);
//   - the damage-rate limit Ḋ_max caps every step's damage growth at Ḋ_max Δt, so with
//     D1 = 0 the history is the ramp D = Ḋ_max (t − t_onset); a limit that is never reached
//     changes nothing, bit for bit;
//   - nonlocal damage (damage_length) is step 7 with the averaged plastic strain increment
//     Δt q̄ in place of the point's own: fed its own Δε_p/Δt it gives the local history, fed
//     nothing it does not damage by plastic strain (tension, step 6, stays local).
//
// The parameter set is the illustrative ceramic of Johnson & Holmquist 1994 ("An improved
// computational constitutive model for brittle materials", AIP Conf. Proc. 309, 981–984), as
// reproduced in the Altair Radioss /MAT/LAW79 (JOHN_HOLM) manual's input example ("Al2O3",
// their ref. [1]): ρ0 = 3700 kg/m³, G = 90 GPa, A = 0.93, B = 0.31, M = 0.6, N = 0.6, C = 0,
// T = 0.2 GPa, HEL = 2.8 GPa, P_HEL = 1.46 GPa, D1 = 0.005, D2 = 1, K1 = 131 GPa, K2 = K3 = 0;
// no σ*_fmax is given (no cap); ε̇0 = 1/s and β = 1 as in method.md. (The 1994 paper itself
// was not available to check the transcription; the set passes method.md §7's consistency
// checks below: HEL from the EOS 2.78 GPa against 2.8, A (1 + T*)^N = 1.004.)
// With K2 = K3 = 0 and C = 0, P = K1 μ + ΔP and the surfaces are rate-free, so the hand
// evaluations below are exact up to round-off.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "material_sets.hpp"
#include "shard/materials/jh2_strength.hpp"
#include "shard/materials/material.hpp"
#include "shard/materials/material_point.hpp"

namespace shard {
namespace {

using test::GPa;

MaterialParams jh1994() {
  MaterialParams p;
  p.name = "jh1994-ceramic";
  p.source = "Johnson & Holmquist 1994, AIP Conf. Proc. 309, 981 (via the Radioss LAW79 example)";
  p.eos = EosKind::jh2_polynomial;
  p.strength = StrengthKind::jh2;
  p.rho0 = 3700;
  p.G = 90 * GPa;
  p.A = 0.93;
  p.B = 0.31;
  p.M = 0.6;
  p.N = 0.6;
  p.C = 0.0;
  p.T = 0.2 * GPa;
  p.HEL = 2.8 * GPa;
  p.P_HEL = 1.46 * GPa;
  p.sigma_HEL = 1.5 * (p.HEL - p.P_HEL);
  p.D1 = 0.005;
  p.D2 = 1.0;
  p.K1 = 131 * GPa;
  p.K2 = 0;
  p.K3 = 0;
  p.sigma_fmax = 1e30;  // not given: no cap
  p.beta = 1.0;
  p.eps0 = 1.0;
  return p;
}

// The path: uniaxial strain to 3 % in 3000 steps at 1e4 1/s (Δt = 1 ns).
constexpr double kStrain = 0.03, kRate = 1e4;
constexpr int kSteps = 3000;
constexpr double kDt = kStrain / kSteps / kRate;

std::vector<PointRow> run(const MaterialParams& p, Jh2Update mode) {
  return run_material_point(Material(p), PointPath::uniaxial_strain, kStrain, false, kSteps,
                            kRate, mode);
}

// Strain at which the elastic uniaxial path meets the intact surface: σ_e = 2G |ln λ| (the
// hypoelastic deviator along the log-strain path) = σ_HEL A (K1 μ/P_HEL + T*)^N, μ = 1/λ − 1.
double yield_strain(const MaterialParams& p) {
  const double Ts = p.T / p.P_HEL;
  auto f = [&](double e) {
    const double lam = 1 - e;
    return 2 * p.G * -std::log(lam) - p.sigma_HEL * p.A * std::pow(p.K1 * (1 / lam - 1) / p.P_HEL + Ts, p.N);
  };
  double a = 1e-6, b = 0.02;
  for (int k = 0; k < 200; ++k) {
    const double c = 0.5 * (a + b);
    (f(c) > 0 ? b : a) = c;
  }
  return 0.5 * (a + b);
}

int first_damaged(const std::vector<PointRow>& rows) {
  for (const PointRow& r : rows)
    if (r.D > 0) return r.step;
  return -1;
}

const Jh2Update kModes[] = {Jh2Update::explicit_lagged, Jh2Update::iterative};
const char* name(Jh2Update m) { return m == Jh2Update::iterative ? "iterative" : "explicit"; }

TEST(Jh2_1994, ConsistencyChecksOfMethodSection7) {
  const MaterialParams p = jh1994();
  const double mu = p.P_HEL / p.K1;  // P(μ_HEL) = P_HEL with the linear EOS
  const double hel = p.P_HEL + 4.0 / 3.0 * p.G * mu / (1 + mu);
  EXPECT_NEAR(hel / p.HEL, 1.0, 0.01);  // 2.78 GPa
  EXPECT_NEAR(p.A * std::pow(1 + p.T / p.P_HEL, p.N), 1.0, 0.005);
}

TEST(Jh2_1994, GradualDamageFollowsStep7InEveryStep) {
  // D1 = 0.005: the point yields where the elastic path meets the intact surface and then
  // damages step by step, ΔD = Δε_p / (D1 (P* + T*)^D2) with P = P^{n+1} (iterative) or Pⁿ
  // (explicit, lagged) — step 7 recomputed from the output rows.
  const MaterialParams p = jh1994();
  const double ey = yield_strain(p), Ts = p.T / p.P_HEL;
  for (Jh2Update mode : kModes) {
    const auto rows = run(p, mode);
    const int k0 = first_damaged(rows);
    ASSERT_GT(k0, 0) << name(mode);
    // onset within two steps of the intersection (the explicit update tests the lagged Pⁿ
    // and σ_e, one step late at most; plus the step the crossing falls in)
    EXPECT_NEAR(rows[k0].strain, ey, 2.0 * kStrain / kSteps) << name(mode);
    int checked = 0;
    for (int k = k0; k < kSteps && rows[k].D < 1.0; ++k) {
      const double P = mode == Jh2Update::iterative ? rows[k].pressure : rows[k - 1].pressure;
      const double ef = p.D1 * std::pow(P / p.P_HEL + Ts, p.D2);
      const double dD = rows[k].D - rows[k - 1].D, deps = rows[k].plastic_strain - rows[k - 1].plastic_strain;
      // the iterative solve's tolerance is 1e-10 relative; round-off of the sums otherwise
      EXPECT_NEAR(dD, deps / ef, 1e-9 * std::max(rows[k].D, 1e-6)) << name(mode) << " step " << k;
      ++checked;
    }
    EXPECT_GT(checked, 20) << name(mode);
    EXPECT_GT(rows.back().D, 0.0);
  }
}

TEST(Jh2_1994, D1ZeroFailsAtOnceThenFollowsTheFracturedSurface) {
  MaterialParams p = jh1994();
  p.D1 = 0.0;  // Johnson & Holmquist's instantaneous failure
  const double ey = yield_strain(p);
  for (Jh2Update mode : kModes) {
    const auto rows = run(p, mode);
    const int k0 = first_damaged(rows);
    ASSERT_GT(k0, 0) << name(mode);
    EXPECT_NEAR(rows[k0].strain, ey, 2.0 * kStrain / kSteps) << name(mode);
    // No partial damage: the step that damages fails the point.
    EXPECT_EQ(rows[k0].D, 1.0) << name(mode);
    for (int k = 1; k < k0; ++k) {
      // elastic before: σ_e = 2G |ln λ| to round-off, no damage, no bulking
      EXPECT_EQ(rows[k].D, 0.0);
      EXPECT_NEAR(rows[k].sigma_eq / (2 * p.G * -std::log(1 - rows[k].strain)), 1.0, 1e-9);
      EXPECT_EQ(rows[k].dP_bulk, 0.0);
    }
    // After: never above the fractured surface σ_f = σ_HEL B (P/P_HEL)^M, at P^{n+1}
    // (iterative) or the lagged Pⁿ (explicit), and on it while loading goes on. The iterative
    // update is on it from the failing step; the explicit one is not for a while (~110 steps
    // here): the failing step's bulking raises Pⁿ and with it the lagged surface, and the
    // trial needs that long to reach it again (README "Explicit vs iterative JH-2").
    for (int k = k0; k <= kSteps; ++k) {
      const double P = mode == Jh2Update::iterative ? rows[k].pressure : rows[k - 1].pressure;
      const double sf = p.sigma_HEL * p.B * std::pow(P / p.P_HEL, p.M);
      ASSERT_LE(rows[k].sigma_eq, sf * (1 + 1e-9)) << name(mode) << " step " << k;
      if (mode == Jh2Update::iterative || k > (k0 + kSteps) / 2) {
        ASSERT_NEAR(rows[k].sigma_eq / sf, 1.0, 1e-9) << name(mode) << " step " << k;
      }
    }
  }
}

TEST(Jh2_1994, BulkingOfTheFailureStepReleasesTheElasticEnergy) {
  // D1 = 0, iterative: the failing step releases ΔU = [σ_i² − σ_f²]/(6G) at P^{n+1} and
  // step 14 turns β of it into ΔP = −K1 μ + √((K1 μ)² + 2 β K1 ΔU) (ΔPⁿ = 0), consistent with
  // P^{n+1} = K1 μ + ΔP. With B = 0 as well, σ_f = 0 and the failed point has no strength.
  for (double B : {0.31, 0.0}) {
    MaterialParams p = jh1994();
    p.D1 = 0.0;
    p.B = B;
    const auto rows = run(p, Jh2Update::iterative);
    const int k0 = first_damaged(rows);
    ASSERT_GT(k0, 0);
    const PointRow& r = rows[k0];
    const double mu = r.rho / p.rho0 - 1, P = r.pressure, Ps = P / p.P_HEL, Ts = p.T / p.P_HEL;
    const double si = p.sigma_HEL * p.A * std::pow(Ps + Ts, p.N);
    const double sf = p.sigma_HEL * B * std::pow(Ps, p.M);
    const double dU = (si * si - sf * sf) / (6 * p.G);
    const double dP = -p.K1 * mu + std::sqrt(std::pow(p.K1 * mu, 2) + 2 * p.beta * p.K1 * dU);
    EXPECT_GT(dP, 0.0);
    EXPECT_NEAR(r.dP_bulk / dP, 1.0, 1e-8) << "B = " << B;
    EXPECT_NEAR(P / (p.K1 * mu + dP), 1.0, 1e-9) << "B = " << B;
    if (B == 0.0) {
      for (int k = k0; k <= kSteps; ++k) EXPECT_EQ(rows[k].sigma_eq, 0.0) << "step " << k;
    }
  }
}

TEST(Jh2DamageRateLimit, D1ZeroBecomesARampAtTheLimit) {
  // Ḋ_max = 1/(40 Δt). Iterative: from the onset the damage grows by exactly Ḋ_max Δt =
  // 0.025 a step and reaches 1 in 40 steps instead of in one. Explicit: the first step of the
  // ramp, then the bulking lift of the lagged surface makes the next steps elastic (as
  // without the limit, D1ZeroFailsAtOnce…), so the ramp comes in stairs; no step exceeds
  // Ḋ_max Δt and the point still fails before the end of the path.
  MaterialParams p = jh1994();
  p.D1 = 0.0;
  p.damage_rate_limit = 1.0 / (40 * kDt);
  const double ey = yield_strain(p), cap = p.damage_rate_limit * kDt;
  for (Jh2Update mode : kModes) {
    const auto rows = run(p, mode);
    const int k0 = first_damaged(rows);
    ASSERT_GT(k0, 0) << name(mode);
    EXPECT_NEAR(rows[k0].strain, ey, 2.0 * kStrain / kSteps) << name(mode);
    EXPECT_NEAR(rows[k0].D, cap, 1e-12) << name(mode);
    for (int k = k0 + 1; k <= kSteps; ++k)
      ASSERT_LE(rows[k].D - rows[k - 1].D, cap * (1 + 1e-12)) << name(mode) << " step " << k;
    EXPECT_EQ(rows.back().D, 1.0) << name(mode);
    if (mode == Jh2Update::iterative)
      for (int k = k0; k < k0 + 45; ++k) {
        const double ramp = std::min(1.0, (k - k0 + 1) * cap);
        EXPECT_NEAR(rows[k].D, ramp, 1e-12) << name(mode) << " step " << k;
      }
  }
}

TEST(Jh2DamageRateLimit, CapsEveryStepAndAnUnreachedLimitChangesNothing) {
  const MaterialParams free = jh1994();
  for (Jh2Update mode : kModes) {
    const auto base = run(free, mode);
    // A limit far above any step's growth: the same history, bit for bit.
    MaterialParams loose = free;
    loose.damage_rate_limit = 1e30;
    const auto same = run(loose, mode);
    ASSERT_EQ(same.size(), base.size());
    for (std::size_t k = 0; k < base.size(); ++k) {
      ASSERT_EQ(same[k].D, base[k].D) << name(mode) << " row " << k;
      ASSERT_EQ(same[k].pressure, base[k].pressure);
      ASSERT_EQ(same[k].sigma_eq, base[k].sigma_eq);
    }
    // A limit below the unlimited growth: no step exceeds it, and it does bind.
    double max_free = 0;
    for (std::size_t k = 1; k < base.size(); ++k) max_free = std::max(max_free, base[k].D - base[k - 1].D);
    MaterialParams tight = free;
    tight.damage_rate_limit = 0.25 * max_free / kDt;
    const auto capped = run(tight, mode);
    bool bound = false;
    for (std::size_t k = 1; k < capped.size(); ++k) {
      const double dD = capped[k].D - capped[k - 1].D;
      EXPECT_LE(dD, tight.damage_rate_limit * kDt * (1 + 1e-12)) << name(mode) << " row " << k;
      bound = bound || dD > 0.999 * tight.damage_rate_limit * kDt;
    }
    EXPECT_TRUE(bound) << name(mode);
  }
}

TEST(Jh2DamageRateLimit, TensionAndB4CSnapBackAreRateLimitedToo) {
  // Failure in tension (P* + T* ≤ 0, method.md §7 step 6) grows at Ḋ_max instead of at once —
  // and goes on while the point sits on its tensile floor −T (1 − D) — and B4C's snap-back (r > 1: the iterative update fails it in the onset step,
  // test_jh2.cpp) becomes a ramp that the consistent solve still converges on.
  const MaterialParams b4c = test::b4c_params();
  MaterialParams lim = b4c;
  lim.damage_rate_limit = 1e6;  // 1/us
  const Material m(lim);
  const double rho = lim.rho0 * 0.99;  // K1 μ = −2.33 GPa < −T
  StrainRate d;
  d.xx = 1e4;
  for (Jh2Update mode : kModes) {
    PointState s = m.initial_state(rho, 0.0);
    for (int k = 1; k <= 3; ++k) {
      PointState out;
      m.update(s, d, 1e-9, rho, 0.0, mode, out);
      EXPECT_NEAR(out.D, k * 1e-3, 1e-15) << name(mode);  // Ḋ_max Δt = 1e6 × 1e-9
      s = out;
    }
  }
  const auto rows = run_material_point(m, PointPath::uniaxial_strain, 0.05, false, 400, 1e5,
                                       Jh2Update::iterative);
  const double dt = 0.05 / 400 / 1e5;
  const int k0 = first_damaged(rows);
  ASSERT_GT(k0, 0);
  EXPECT_NEAR(rows[k0].D, 1e6 * dt, 1e-12);  // not 1: the first step of the ramp
  EXPECT_NEAR(rows[k0 + 1].D, 2e6 * dt, 1e-12);
}


// A compression path stepped by hand (Δt = 1 ns, ε̇ = 1e5 1/s, to 5 %): the state, the
// strain rate and the density of each step, the same for the routes compared.
struct PathStep {
  StrainRate d;
  double rho;
};
std::vector<PathStep> compression_path(const MaterialParams& p) {
  std::vector<PathStep> path;
  double rho = p.rho0;
  for (int k = 0; k < 500; ++k) {
    PathStep st;
    st.d.xx = -1e5;
    rho *= std::exp(1e5 * 1e-9);
    st.rho = rho;
    path.push_back(st);
  }
  return path;
}

TEST(Jh2NonlocalDamage, OwnIncrementAsTheAverageGivesTheLocalHistory) {
  // Step 7 with Δt q̄, q̄ = the local solution's own Δε_p/Δt of the step, is step 7 itself:
  // the nonlocal route then follows the local one to round-off (the iterative one to its
  // solve tolerance, 1e-10 in D), through damage onset and complete failure.
  const MaterialParams local = jh1994();
  MaterialParams nl = local;
  nl.damage_length = 1e-3;
  const Material ml(local), mn(nl);
  const double dt = 1e-9;
  for (Jh2Update mode : kModes) {
    PointState s = ml.initial_state(local.rho0, 0.0);
    bool failed = false;
    for (const PathStep& st : compression_path(local)) {
      PointState a, b;
      ml.update(s, st.d, dt, st.rho, 0.0, mode, a);
      const double q = (a.eps_p - s.eps_p) / dt;
      mn.update(s, st.d, dt, st.rho, 0.0, mode, b, &q);
      EXPECT_EQ(a.damage_driver, 0.0);  // a local material reports none
      ASSERT_NEAR(b.D, a.D, 1e-9) << name(mode);
      ASSERT_NEAR(b.P, a.P, 1e-6 * std::abs(a.P) + 1.0) << name(mode);
      ASSERT_NEAR(b.sig_e, a.sig_e, 1e-6 * a.sig_e + 1.0) << name(mode);
      failed = failed || a.D == 1.0;
      s = a;
    }
    EXPECT_TRUE(failed) << name(mode);  // the path went through complete failure
  }
}

TEST(Jh2NonlocalDamage, NoAverageNoPlasticDamageButTensionStaysLocal) {
  MaterialParams nl = jh1994();
  nl.damage_length = 1e-3;
  const Material m(nl);
  for (Jh2Update mode : kModes) {
    PointState s = m.initial_state(nl.rho0, 0.0);
    double plastic = 0;
    for (const PathStep& st : compression_path(nl)) {
      PointState out;
      const double q = 0.0;
      m.update(s, st.d, 1e-9, st.rho, 0.0, mode, out, &q);
      ASSERT_EQ(out.D, 0.0) << name(mode);  // yields, but its neighbourhood does not
      // The driver is the point's plastic strain rate: Δε_p/Δt of step 5.
      EXPECT_NEAR(out.damage_driver * 1e-9, out.eps_p - s.eps_p, 1e-15) << name(mode);
      plastic = std::max(plastic, out.damage_driver);
      s = out;
    }
    EXPECT_GT(plastic, 0.0) << name(mode);
    // Tension: P* + T* ≤ 0 fails the point at once whatever the average (step 6, local).
    const double rho = nl.rho0 * 0.997;  // K1 μ = −0.39 GPa < −T = −0.2 GPa
    StrainRate d;
    d.xx = 1e4;
    PointState t = m.initial_state(rho, 0.0), out;
    const double q = 0.0;
    m.update(t, d, 1e-9, rho, 0.0, mode, out, &q);
    EXPECT_EQ(out.D, 1.0) << name(mode);
  }
}

TEST(Jh2NonlocalDamage, D1ZeroFailsOnceTheAverageIsPositive) {
  MaterialParams nl = jh1994();
  nl.D1 = 0.0;
  nl.damage_length = 1e-3;
  const Material m(nl);
  StrainRate d;
  d.xx = -1e5;
  for (Jh2Update mode : kModes) {
    const PointState s = m.initial_state(nl.rho0 * 1.001, 0.0);  // intact, elastic step
    PointState out;
    const double q = 1e-3, q0 = 0.0;
    m.update(s, d, 1e-9, nl.rho0 * 1.0011, 0.0, mode, out, &q);
    EXPECT_EQ(out.D, 1.0) << name(mode);
    m.update(s, d, 1e-9, nl.rho0 * 1.0011, 0.0, mode, out, &q0);
    EXPECT_EQ(out.D, 0.0) << name(mode);
  }
}

}  // namespace
}  // namespace shard
