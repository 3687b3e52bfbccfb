// The pair kernel (interaction/pair_kernel.hpp; method.md §3, §5) on hand-placed particles:
// the contact rules against the acoustic Riemann solution, MUSCL on linear fields, and the
// canonical orientation — the pair seen from either particle is the same computation, so
// tractions are exact negatives and contact velocities equal, bit for bit.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "shard/interaction/pair_kernel.hpp"

namespace shard {
namespace {

using P = PairParticle<double>;

P particle(double vx, double vy, double sxx, double syy, double sxy, double Z = 2e7,
           double Zs = 1e7, double c = 6000, double body = 0, double flags = 0) {
  P p{};
  p.vx = vx;
  p.vy = vy;
  p.sxx = sxx;
  p.syy = syy;
  p.sxy = sxy;
  p.Z = Z;
  p.Zs = Zs;
  p.c3 = c / 3.0;
  p.vol = 1e-8;
  p.body = body;
  p.flags = flags;
  return p;
}

constexpr double kRule[] = {0.0, 1.0, 2.0};  // bonded, no_tension, sliding
const double kDx = 1e-4;                      // pair along +x: n = (1, 0)

template <class Recon = FirstOrder>
PairContactT<double> contact(const P& l, const P& r, ContactRule rule, double dx = kDx) {
  return contact_pair<Recon>(l, r, dx, 0.0, 1.0, 0.0, kRule[static_cast<int>(rule)]);
}

TEST(PairKernel, BondedContactCarriesTension) {
  // Separating at ±1 m/s from a stress-free state: σ* = Z (u_r − u_l)/2 = +Z (tension).
  const auto c = contact(particle(-1, 0, 0, 0, 0), particle(1, 0, 0, 0, 0), ContactRule::bonded);
  EXPECT_NEAR(c.Tx, 2e7, 1e-6);
  EXPECT_NEAR(c.vlx, 0.0, 1e-12);
}

TEST(PairKernel, ReleasedContactIsTractionFree) {
  // Same separating pair across a body interface: no traction, each side at its own
  // characteristic velocity u ∓ σ/Z (here σ = 0: its own velocity).
  for (ContactRule rule : {ContactRule::sliding, ContactRule::no_tension}) {
    const auto c = contact(particle(-1, 0.5, 0, 0, 0), particle(1, -0.5, 0, 0, 0), rule);
    EXPECT_EQ(c.Tx, 0.0);
    EXPECT_EQ(c.Ty, 0.0);
    EXPECT_NEAR(c.vlx, -1.0, 1e-12);
    EXPECT_NEAR(c.vrx, 1.0, 1e-12);
  }
}

TEST(PairKernel, SlidingContactCarriesNoShear) {
  // Closing head-on pair (no colour gradients: the interface normal is the pair direction)
  // with relative tangential motion: compressive normal traction is carried, shear is not
  // (frictionless), and momentum exchange is purely normal. The contact moves with the mean
  // tangential velocity (frictionless_contact.hpp).
  const auto a = particle(1, 2, 0, 0, 0), b = particle(-1, -2, 0, 0, 0);
  const auto c = contact(a, b, ContactRule::sliding);
  EXPECT_NEAR(c.Tx, -2e7, 1e-6);
  EXPECT_EQ(c.Ty, 0.0);
  EXPECT_NEAR(c.vly, 0.0, 1e-12);
  EXPECT_NEAR(c.vlx, 0.0, 1e-12);  // u* of the normal problem
  EXPECT_EQ(c.vlx, c.vrx);
  EXPECT_EQ(c.vly, c.vry);
  const auto bonded = contact(a, b, ContactRule::bonded);
  EXPECT_NEAR(bonded.Ty, -2e7 * 0.5 * 2.0, 1e-6);  // τ* = −Zs (w_l − w_r)/2 = −Zs·2
}

// The frictionless contact in the interface frame (frictionless_contact.hpp). The interface
// normal N comes from the rows' foreign colour gradients: N = (c_l − c_r)/|c_l − c_r|.
void set_colour(P& p, double cx, double cy) {
  p.g[PairInputs::colour_x] = cx;
  p.g[PairInputs::colour_y] = cy;
}

PairContactT<double> oblique(const P& l, const P& r, ContactRule rule, double nx, double ny) {
  const double n = std::sqrt(nx * nx + ny * ny);
  return contact_pair<FirstOrder>(l, r, kDx * nx / n, kDx * ny / n, nx / n, ny / n,
                                  kRule[static_cast<int>(rule)]);
}

TEST(PairKernel, ColourGradientsGiveTheInterfaceNormal) {
  double Nx = 0, Ny = 0;
  frictionless::interface_normal(0.3, 2.0, -0.3, -1.0, 1.0, 0.0, Nx, Ny);  // c_l − c_r = (0.6, 3)
  EXPECT_NEAR(Nx, 0.6 / std::hypot(0.6, 3.0), 1e-15);
  EXPECT_NEAR(Ny, 3.0 / std::hypot(0.6, 3.0), 1e-15);
  frictionless::interface_normal(0.0, 0.0, 0.0, 0.0, 0.6, 0.8, Nx, Ny);  // nothing known: n
  EXPECT_EQ(Nx, 0.6);
  EXPECT_EQ(Ny, 0.8);
}

// An oblique pair across a frictionless interface of normal N = ŷ (a free-slip wall, or two
// bodies stacked in y), in the state of a plane wave running along it: σ_xx ≠ σ_yy, σ_xy = 0,
// both sides alike. Nothing slides and the interface carries no shear, so the contact must be
// the bonded one: T* = σ n. The pair-frame rule (τ* = 0) gave T* = σn n instead, which is
// what distorted plane waves between free-slip walls.
TEST(PairKernel, SlidingContactIsBondedForAPlaneWaveAlongTheInterface) {
  const double sxx = -3e8, syy = -1e8, n = std::sqrt(0.5);
  P a = particle(5, 0, sxx, syy, 0), b = particle(5, 0, sxx, syy, 0);
  set_colour(a, 0, 1);
  set_colour(b, 0, -1);
  const auto s = oblique(a, b, ContactRule::sliding, 1, 1);
  const auto k = oblique(a, b, ContactRule::bonded, 1, 1);
  EXPECT_NEAR(s.Tx, sxx * n, 1e-12 * std::fabs(sxx));
  EXPECT_NEAR(s.Ty, syy * n, 1e-12 * std::fabs(sxx));
  EXPECT_NEAR(k.Tx, sxx * n, 1e-12 * std::fabs(sxx));
  EXPECT_NEAR(k.Ty, syy * n, 1e-12 * std::fabs(sxx));
  EXPECT_NEAR(s.vlx, 5.0, 1e-12);
  EXPECT_NEAR(s.vly, 0.0, 1e-12);
  // The pair-frame rule (no colour gradients: N = n) drops τ = t·σ·n = (σ_yy − σ_xx)/2 here.
  const P a0 = particle(5, 0, sxx, syy, 0), b0 = particle(5, 0, sxx, syy, 0);
  const auto p = oblique(a0, b0, ContactRule::sliding, 1, 1);
  EXPECT_NEAR(std::hypot(p.Tx - sxx * n, p.Ty - syy * n), std::fabs(syy - sxx) / 2, 1e-6);
}

TEST(PairKernel, SlidingContactIgnoresSlipAndInterfaceShear) {
  // Same kind of oblique pair; now the two sides slip along the interface (v_T differs) and
  // carry an interface shear σ_xy. A frictionless interface transmits neither: the traction
  // equals the one without slip for the stress with σ_NT removed, σ' = σ − σ_xy (x̂ŷ + ŷx̂).
  const double sxx = -3e8, syy = -1e8, sxy = 4e7;
  P a = particle(7, -1, sxx, syy, sxy), b = particle(-3, -1, sxx, syy, -sxy);
  set_colour(a, 0, 2);
  set_colour(b, 0, -2);
  const auto s = oblique(a, b, ContactRule::sliding, 2, 1);
  const double nx = 2 / std::sqrt(5.0), ny = 1 / std::sqrt(5.0);
  EXPECT_NEAR(s.Tx, sxx * nx, 1e-9 * std::fabs(sxx));  // σ' n, the same on both sides
  EXPECT_NEAR(s.Ty, syy * ny, 1e-9 * std::fabs(sxx));
  EXPECT_NEAR(s.vlx, 2.0, 1e-9);  // the mean tangential velocity
  EXPECT_NEAR(s.vly, -1.0, 1e-9);
  EXPECT_EQ(s.vlx, s.vrx);
}

TEST(PairKernel, SlidingContactReleasesOnlyAcrossTheInterface) {
  // Tension along a wall, compression across it (σ_xx > 0, σ_yy < 0): the wall is pressed,
  // the contact holds. The pair-frame test σn* > 0 would have released it (σn = 1e8 here).
  P a = particle(0, 0, 3e8, -1e8, 0), b = particle(0, 0, 3e8, -1e8, 0);
  set_colour(a, 0, 1);
  set_colour(b, 0, -1);
  const auto held = oblique(a, b, ContactRule::sliding, 1, 1);
  EXPECT_GT(held.Tx + held.Ty, 0.0);  // the pair traction itself is tensile along n
  EXPECT_LT(held.Ty, 0.0);            // but pushes the left side away from the interface
  // Pulled across the interface (σ_yy > 0): released, no traction at all.
  P c = particle(0, 0, -3e8, 1e8, 0), e = particle(0, 0, -3e8, 1e8, 0);
  set_colour(c, 0, 1);
  set_colour(e, 0, -1);
  const auto open = oblique(c, e, ContactRule::sliding, 1, 1);
  EXPECT_EQ(open.Tx, 0.0);
  EXPECT_EQ(open.Ty, 0.0);
}

TEST(PairKernel, ContactSlipSeparatesSlipFromGradients) {
  // A linear field (v = g x, the same gradient on both sides) has no slip; two rigid blocks
  // sliding at 3 m/s along the interface have slip 3 m/s whatever the pair's direction.
  const double g[4] = {100.0, 20.0, -40.0, 10.0}, z[4] = {0, 0, 0, 0};
  const double xj = 0.7e-4, yj = 0.9e-4;  // x_i = 0; N = ŷ, T = (−1, 0)
  const double vjx = g[0] * xj + g[1] * yj, vjy = g[2] * xj + g[3] * yj;
  EXPECT_NEAR(frictionless::contact_slip(0.0, 0.0, vjx, vjy, g, g, xj, yj, 0.0, 1.0), 0.0, 1e-15);
  EXPECT_NEAR(frictionless::contact_slip(1.0, 0.0, -2.0, 0.0, z, z, xj, yj, 0.0, 1.0), 3.0, 1e-15);
}

TEST(PairKernel, ShearFreeSlipTakesNoSlipAcrossAFront) {
  // The partner pass's estimate (frictionless_contact.hpp): N = ŷ, T = (−1, 0), x_i = 0.
  const double z[4] = {0, 0, 0, 0};
  const double xj = 0.7e-4, yj = 0.9e-4;
  // Two rigid blocks sliding at 3 m/s along the interface: slip 3 m/s.
  EXPECT_NEAR(frictionless::shear_free_slip(1.0, 0.0, -2.0, 0.0, z, z, xj, yj, 0.0, 1.0), 3.0, 1e-15);
  // A shear-free linear field along the interface (v_x = a x + b, v_y = 0): no slip.
  const double a = 2e5, g[4] = {a, 0, 0, 0};
  EXPECT_NEAR(frictionless::shear_free_slip(1.0, 0.0, 1.0 + a * xj, 0.0, g, g, xj, yj, 0.0, 1.0), 0.0, 1e-12);
  // A front running along the interface, v_x = V tanh(x/w), v_y = 0, each side with its own
  // exact derivative: the jump lies between the two linear predictions, so no slip — the
  // mean prediction (contact_slip) takes a part of the jump as slip.
  const double V = 5.0, w = 1e-4, xi = 0.2e-4, xf = 0.9e-4;  // one side of the inflection
  auto vx = [&](double x) { return V * std::tanh(x / w); };
  auto dvx = [&](double x) { const double c = std::cosh(x / w); return V / (w * c * c); };
  const double gi[4] = {dvx(xi), 0, 0, 0}, gj[4] = {dvx(xf), 0, 0, 0};
  const double dx = xf - xi;
  EXPECT_EQ(frictionless::shear_free_slip(vx(xi), 0.0, vx(xf), 0.0, gi, gj, dx, yj, 0.0, 1.0), 0.0);
  EXPECT_GT(std::fabs(frictionless::contact_slip(vx(xi), 0.0, vx(xf), 0.0, gi, gj, dx, yj, 0.0, 1.0)),
            0.01 * std::fabs(vx(xf) - vx(xi)));  // 2.3 % of the jump here
}

TEST(PairKernel, TheColourOfABodyIncludesTheBodiesOnItsSide) {
  // frictionless::interface_colour: a row facing two bodies on one side (c_1, c_2 at ±40° from
  // x̂) and one behind it (c_3 = −x̂): its colour for body 1 is c_1 + c_2, for body 3 c_3 alone.
  const double cx[3] = {0.766, 0.766, -1.0}, cy[3] = {-0.643, 0.643, 0.0};
  double ox, oy;
  frictionless::interface_colour(cx, cy, 3, 0, ox, oy);
  EXPECT_DOUBLE_EQ(ox, 1.532);
  EXPECT_DOUBLE_EQ(oy, 0.0);
  frictionless::interface_colour(cx, cy, 3, 2, ox, oy);
  EXPECT_EQ(ox, -1.0);
  EXPECT_EQ(oy, 0.0);
}

TEST(PairKernel, TheRuleFollowsBodiesImagesAndFailure) {
  using kernel_detail::pair_rule;
  const auto same = particle(0, 0, 0, 0, 0, 2e7, 1e7, 6000, 0, 0);
  EXPECT_EQ(pair_rule(same, same), 0.0);                                      // one body: bonded
  EXPECT_EQ(pair_rule(same, particle(0, 0, 0, 0, 0, 2e7, 1e7, 6000, 1, 0)), 2.0);  // bodies slide
  const auto wall_image = particle(0, 0, 0, 0, 0, 2e7, 1e7, 6000, 0, 2);      // free-slip wall
  EXPECT_EQ(pair_rule(same, wall_image), 2.0);
  const auto failed = particle(0, 0, 0, 0, 0, 2e7, 1e7, 6000, 0, 4);
  EXPECT_EQ(pair_rule(failed, failed), 1.0);  // two failed particles: no tension
  EXPECT_EQ(pair_rule(same, failed), 0.0);    // one intact side: bonded
}

TEST(PairKernel, MusclIsExactOnLinearFields) {
  // v = g x, σ = σ0 + s x along the pair: the reconstructed states meet at the midpoint
  // value, so the contact velocity is the linear field there.
  const double g = 100.0, s = 1e12, xj = 1e-4;
  P a = particle(0, 0, 0, 0, 0), b = particle(g * xj, 0, s * xj, 0, 0);
  for (P* p : {&a, &b}) {
    p->g[PairInputs::vxx] = g;
    p->g[PairInputs::sxx_x] = s;
  }
  const auto c = contact<MusclMinmod>(a, b, ContactRule::bonded, xj);
  EXPECT_NEAR(c.vlx, g * 0.5e-4, 1e-12);
  EXPECT_NEAR(c.Tx, s * 0.5e-4, 1e-3);
}

TEST(PairKernel, MinmodLimitsAgainstPairDifference) {
  // A gradient twice the pair difference is limited to the pair difference: the left state
  // at the midpoint is u_l + Δu/2, not u_l + Δu; the right side has a flat gradient (first
  // order there): u* = (0.5 + 1)/2.
  P a = particle(0, 0, 0, 0, 0), b = particle(1, 0, 0, 0, 0);
  a.g[PairInputs::vxx] = 2.0 / kDx;
  const auto c = contact<MusclMinmod>(a, b, ContactRule::bonded);
  EXPECT_NEAR(c.vlx, 0.75, 1e-12);
}

TEST(PairKernel, StrongShockFallsBackToFirstOrder) {
  // Closing at more than c/3: MUSCL must give the first-order answer.
  P a = particle(1500, 0, 0, 0, 0, 2e7, 1e7, 6000), b = particle(-1500, 0, 0, 0, 0, 2e7, 1e7, 6000);
  a.g[PairInputs::vxx] = b.g[PairInputs::vxx] = -1e7;
  const auto m = contact<MusclMinmod>(a, b, ContactRule::bonded);
  const auto f = contact<FirstOrder>(a, b, ContactRule::bonded);
  EXPECT_EQ(m.Tx, f.Tx);
  EXPECT_EQ(m.vlx, f.vlx);
}

// The swap test: a pair evaluated from a and from b (the same pair, b's view, d → −d) gives
// tractions that are exact negatives and the same contact velocities, for random states,
// every contact rule, both reconstructions, both limiters and the artificial stress.
template <class Recon, bool kArtificial>
void swap_is_exact(std::uint32_t seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Kernel kern(KernelKind::wendland_c2, 1.5e-4);
  auto random_particle = [&](double body, double flags) {
    P p = particle(300 * u(gen), 300 * u(gen), 1e9 * u(gen), 1e9 * u(gen), 3e8 * u(gen),
                   2e7 * (1.5 + u(gen)), 1e7 * (1.5 + u(gen)), 6000 * (1.5 + u(gen)), body, flags);
    p.vol = 1e-8 * (1.5 + u(gen));
    p.axx = 1e7 * u(gen);
    p.ayy = 1e7 * u(gen);
    p.axy = 1e7 * u(gen);
    for (double& g : p.g) g = 1e6 * u(gen) * (&g - p.g < 4 ? 1.0 : 1e7);
    return p;
  };
  int sliding = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const double body_b = trial % 3 == 0 ? 1.0 : 0.0;
    const double flags_a = trial % 5 == 0 ? 4.0 : 0.0, flags_b = trial % 7 == 0 ? 4.0 : (trial % 11 == 0 ? 2.0 : 0.0);
    const P a = random_particle(0.0, flags_a), b = random_particle(body_b, flags_b);
    const double dx = 2e-4 * u(gen), dy = 2e-4 * u(gen);
    const PairGeometry<double> ga = pair_geometry(dx, dy, kern), gb = pair_geometry(-dx, -dy, kern);
    PairContactT<double> ca, cb;
    const PairTermsT<double> ra = pair_rates<Recon, kArtificial>(a, b, dx, dy, ga, kern, 1.0 / kern.value(1e-4), &ca);
    const PairTermsT<double> rb = pair_rates<Recon, kArtificial>(b, a, -dx, -dy, gb, kern, 1.0 / kern.value(1e-4), &cb);
    // Each side's evaluation is the exact mirror of the other's: opposite tractions, and the
    // velocity each particle sees at the contact is the same from both evaluations.
    ASSERT_EQ(ca.Tx, -cb.Tx) << trial;
    ASSERT_EQ(ca.Ty, -cb.Ty) << trial;
    ASSERT_EQ(ca.vlx, cb.vrx) << trial;
    ASSERT_EQ(ca.vly, cb.vry) << trial;
    ASSERT_EQ(ca.vrx, cb.vlx) << trial;
    ASSERT_EQ(ca.vry, cb.vly) << trial;
    // The geometry seen from b is the exact mirror of a's (n → −n, same |W'|), so the rates
    // of the two sides are the same traction with opposite signs times each side's 2 V |W'|.
    ASSERT_EQ(ga.nx, -gb.nx);
    ASSERT_EQ(ga.ny, -gb.ny);
    ASSERT_EQ(ga.wd, gb.wd);
    ASSERT_EQ(ra.k2, 2.0 * b.vol * ga.wd) << trial;
    ASSERT_EQ(rb.k2, 2.0 * a.vol * gb.wd) << trial;
    ASSERT_EQ(ra.ax, ca.Tx) << trial;
    ASSERT_EQ(rb.ax, -ca.Tx) << trial;
    sliding += kernel_detail::pair_rule(a, b) == 2.0;
  }
  // The frictionless rule (random colour gradients: an interface normal that is not n) is
  // among the cases.
  EXPECT_GT(sliding, 400);
}

// simd::fma, which the kernels use where the mirror allows it: one rounding on a target with
// FMA, two on one without, and the same in every backend of a build (the SIMD and scalar
// passes agree bit for bit). With a = 1 + 2⁻³⁰, b = 1 − 2⁻³⁰: a b − 1 = −2⁻⁶⁰ exactly, which the
// product rounded first (to 1) loses.
TEST(PairKernel, FusedMultiplyAddRoundsOnceWhereTheTargetHasIt) {
  const double a = 1.0 + std::ldexp(1.0, -30), b = 1.0 - std::ldexp(1.0, -30);
  const double fused = simd::fma(a, b, -1.0);
  EXPECT_EQ(fused, simd::kFused ? -std::ldexp(1.0, -60) : 0.0);
  using R = simd::Pack<simd::kWidth>;
  const R v = simd::fma(R(a), R(b), R(-1.0));
  for (int l = 0; l < simd::kWidth; ++l) EXPECT_EQ(v.lane(l), fused) << "lane " << l;
  EXPECT_EQ(simd::fma(simd::Pack<1>(a), simd::Pack<1>(b), simd::Pack<1>(-1.0)).v, fused);
}

TEST(PairKernel, SwappingTheSidesGivesTheExactNegative) {
  swap_is_exact<FirstOrder, false>(1);
  swap_is_exact<MusclMinmod, false>(2);
  swap_is_exact<MusclVanLeer, false>(3);
  swap_is_exact<MusclMinmod, true>(4);
}

}  // namespace
}  // namespace shard
