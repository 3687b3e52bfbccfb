// The pair passes' sums are canonical (interaction/pair_pass.cpp, gradient_pass.cpp,
// particles/neighbour_list.hpp): each particle sums over its neighbours in key order, one
// after the other, so the rates must be the same bits
//   - for the SIMD passes and the scalar reference (one pair at a time),
//   - for 1 and 2 threads,
//   - for neighbour lists built with and without a skin (the list a restart rebuilds),
//   - for a domain that sees part of the scene as halo copies (rows with no local source,
//     as another rank's particles would be) and the whole scene in one domain.
// The tolerance is zero: any difference is a change in the order or the form of the sums.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "rate_probe.hpp"
#include "scenes.hpp"

namespace shard {
namespace {

using namespace shard::testing;

/// A scene with everything the passes branch on: two bodies in contact (sliding rule, the
/// inter-body interface: frictionless, with body-slot normals), a free-slip wall (frictionless,
/// plane-slot normals) and a symmetry plane (images, corners), random velocities and
/// stresses, and failed particles (no-tension rule). `one_material`: both bodies of one
/// material, so the partner pass (gradient_pass.cpp) also reaches across the body contact,
/// not only across the free-slip wall. `split`: the right body as two bodies (y below and
/// above 5 Δ), so rows where the interfaces meet have per-body colour slots.
BuiltScene busy_scene(Geometry g, Reconstruction recon, double artificial = 0.0, bool one_material = false,
                      bool split = false) {
  const double dx = 1e-4;
  Case c = base_case(g, dx, 1e-6, {elastic_material("a"), elastic_material("b")});
  c.numerics.reconstruction = recon;
  c.numerics.artificial_stress = artificial;
  c.bodies.push_back(rectangle("left", "a", -12 * dx, 0, 0, 10 * dx, Vec2(50, 0)));
  if (split) {
    c.bodies.push_back(rectangle("right_lo", one_material ? "a" : "b", 0, 9 * dx, 0, 5 * dx));
    c.bodies.push_back(rectangle("right_hi", one_material ? "a" : "b", 0, 9 * dx, 5 * dx, 10 * dx));
  } else {
    c.bodies.push_back(rectangle("right", one_material ? "a" : "b", 0, 9 * dx, 0, 10 * dx));
  }
  if (g == Geometry::planar) c.walls.push_back(wall(Vec2(0, 1), Vec2(0, 0), true, false));
  c.walls.push_back(wall(Vec2(0, -1), Vec2(0, 10 * dx), true, true));
  BuiltScene b = build(c);
  ParticleStore& s = b.s;
  std::mt19937 gen(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  s.has_damage = true;
  for (auto* v : {&s.D, &s.dP, &s.sig_e, &s.sig_e_prev}) v->assign(s.n_owned, 0.0);
  for (std::size_t k = 0; k < s.n_owned; ++k) {
    s.x[k] += 0.05 * dx * u(gen);
    s.y[k] = std::max(0.2 * dx, s.y[k] + 0.05 * dx * u(gen));
    s.vx[k] += 30 * u(gen);
    s.vy[k] += 30 * u(gen);
    s.rho[k] *= 1.0 + 0.01 * u(gen);
    s.P[k] = 1e8 * u(gen);
    s.sxx[k] = 5e7 * u(gen);
    s.syy[k] = 5e7 * u(gen);
    s.sxy[k] = 5e7 * u(gen);
    s.szz[k] = -s.sxx[k] - s.syy[k];
    s.D[k] = k % 9 == 0 ? 1.0 : 0.0;
  }
  return b;
}

void expect_same_rates(const Rates& a, const Rates& b) {
  const std::vector<double> Rates::*fields[] = {&Rates::drho, &Rates::ax,  &Rates::ay,  &Rates::hx,
                                                &Rates::hy,   &Rates::power, &Rates::de_hoop,
                                                &Rates::Lxx,  &Rates::Lxy, &Rates::Lyx, &Rates::Lyy,
                                                &Rates::Lzz};
  for (auto f : fields) {
    ASSERT_EQ((a.*f).size(), (b.*f).size());
    for (std::size_t k = 0; k < (a.*f).size(); ++k) ASSERT_EQ((a.*f)[k], (b.*f)[k]) << "particle " << k;
  }
}

struct Variant {
  Geometry g;
  Reconstruction recon;
  double artificial;
  bool one_material = false;
  bool split = false;
};
const Variant kVariants[] = {{Geometry::planar, Reconstruction::muscl, 0.0},
                             {Geometry::planar, Reconstruction::first_order, 0.0},
                             {Geometry::planar, Reconstruction::muscl, 0.3},
                             {Geometry::axisymmetric, Reconstruction::muscl, 0.0},
                             {Geometry::planar, Reconstruction::muscl, 0.0, true},
                             {Geometry::planar, Reconstruction::first_order, 0.0, true},
                             {Geometry::axisymmetric, Reconstruction::muscl, 0.0, true},
                             {Geometry::planar, Reconstruction::muscl, 0.0, true, true},
                             {Geometry::axisymmetric, Reconstruction::muscl, 0.0, true, true}};

/// One rate evaluation of a built scene at t = 0 (lists with a 10 % skin), kept for reading
/// its pair inputs.
struct Evaluated {
  Kernel kernel;
  RateStage stage;
  Rates r;
  explicit Evaluated(BuiltScene& b)
      : kernel(b.c.numerics.kernel, b.c.numerics.h_over_spacing * b.c.scene.spacing),
        stage(interaction_options(b.c), kernel, b.c.scene.geometry, b.c.walls) {
    stage.rebuild(b.s, 0.0, kernel.support() * 1.1);
    stage.evaluate(b.s, 0.0, r);
  }
};

// The busy scene exercises the frictionless contacts (frictionless_contact.hpp) with both
// kinds of interface normal: rows next to the other body have a body-slot colour gradient,
// rows next to the free-slip wall a plane-slot one, and they point towards the interface.
TEST(PairPasses, TheBusySceneHasBothKindsOfInterfaceNormal) {
  BuiltScene b = busy_scene(Geometry::planar, Reconstruction::muscl);
  const Evaluated e(b);
  const PairInputs& t = e.stage.inputs();
  ASSERT_TRUE(t.colour);
  int body = 0, plane = 0;
  for (std::size_t k = 0; k < t.n_owned; ++k) {
    const double cx = t.rows[k].g[PairInputs::colour_x], py = t.plane_colour[2 * k + 1];
    // left body (x < 0) faces the right one along +x; the free-slip wall y = 0 is below
    if (cx != 0.0) {
      ++body;
      EXPECT_EQ(cx > 0.0, b.s.body[k] == 0) << k;
    }
    if (py != 0.0) {
      ++plane;
      EXPECT_LT(py, 0.0) << k;
      EXPECT_LT(b.s.y[k], e.kernel.support()) << k;
    }
  }
  EXPECT_GT(body, 20);
  EXPECT_GT(plane, 20);
}

// Where the left body meets both halves of a split right body, rows have per-body colour
// slots (PairInputs::body_colour, frictionless::interface_colour): a left-body row sees both
// halves on one side, so each slot is their sum, i.e. its body-slot colour gradient (to
// round-off: summed per body, then added); a right-body row at the junction has one slot for
// the left body and one for the other half.
TEST(PairPasses, RowsWhereInterfacesMeetHaveAColourPerBody) {
  BuiltScene b = busy_scene(Geometry::planar, Reconstruction::muscl, 0.0, true, true);
  const Evaluated e(b);
  const PairInputs& t = e.stage.inputs();
  constexpr auto S = static_cast<std::size_t>(PairInputs::kSlotDoubles);
  int left = 0, right = 0;
  for (std::size_t k = 0; k < t.n_owned; ++k) {
    const double* slot = &t.body_colour[S * k];
    if (slot[0] < 0.0) continue;
    ASSERT_GE(slot[3], 0.0) << k;  // never a single slot
    if (b.s.body[k] == 0) {
      ++left;
      const double cx = t.rows[k].g[PairInputs::colour_x], cy = t.rows[k].g[PairInputs::colour_y];
      for (int q = 0; q < 2; ++q) {
        EXPECT_NEAR(slot[3 * q + 1], cx, 1e-12 * std::fabs(cx)) << k;
        EXPECT_NEAR(slot[3 * q + 2], cy, 1e-12 * std::fabs(cx)) << k;
      }
    } else {
      ++right;
      EXPECT_TRUE(slot[0] == 0.0 || slot[3] == 0.0) << k;  // the left body is one of them
    }
  }
  EXPECT_GT(left, 4);
  EXPECT_GT(right, 4);
}

// The partner pass (gradient_pass.cpp) revisits only the rows with a sliding neighbour: with
// the bodies of one material and a free-slip wall, those rows' gradients change (their
// stencils now reach across the contact), every other row's are the same bits as without it.
TEST(PairPasses, ThePartnerPassRevisitsOnlyTheRowsAtContacts) {
  BuiltScene b = busy_scene(Geometry::planar, Reconstruction::muscl, 0.0, true);
  const double h = b.c.numerics.h_over_spacing * b.c.scene.spacing;
  const Kernel kernel(b.c.numerics.kernel, h);
  InteractionOptions without = interaction_options(b.c);
  ASSERT_FALSE(without.body_material.empty());
  without.body_material.clear();
  RateStage with_pass(interaction_options(b.c), kernel, b.c.scene.geometry, b.c.walls);
  RateStage no_pass(without, kernel, b.c.scene.geometry, b.c.walls);
  Rates r1, r2;
  with_pass.rebuild(b.s, 0.0, kernel.support() * 1.1);
  with_pass.evaluate(b.s, 0.0, r1);
  no_pass.rebuild(b.s, 0.0, kernel.support() * 1.1);
  no_pass.evaluate(b.s, 0.0, r2);
  const PairInputs &t1 = with_pass.inputs(), &t2 = no_pass.inputs();
  int changed = 0;
  for (std::size_t k = 0; k < t1.n_owned; ++k) {
    bool same = true;
    for (int f = 0; f < PairInputs::kFieldGrads; ++f) same = same && t1.rows[k].g[f] == t2.rows[k].g[f];
    if (!t1.foreign[k]) {
      EXPECT_TRUE(same) << k;
    }
    changed += same ? 0 : 1;
  }
  EXPECT_GT(changed, 40);
}

TEST(PairPasses, SimdAgreesWithTheScalarReferenceBitwise) {
  for (const Variant& v : kVariants) {
    BuiltScene b = busy_scene(v.g, v.recon, v.artificial, v.one_material, v.split);
    const Rates simd = evaluate(b, PassWidth::simd);
    const Rates scalar = evaluate(b, PassWidth::scalar);
    expect_same_rates(simd, scalar);
  }
}

TEST(PairPasses, OneAndTwoThreadsGiveTheSameBits) {
  const int before = omp_get_max_threads();
  for (const Variant& v : kVariants) {
    BuiltScene b = busy_scene(v.g, v.recon, v.artificial, v.one_material, v.split);
    omp_set_num_threads(1);
    const Rates one = evaluate(b);
    omp_set_num_threads(2);
    const Rates two = evaluate(b);
    expect_same_rates(one, two);
  }
  omp_set_num_threads(before);
}

TEST(PairPasses, TheSkinOfTheListChangesNothing) {
  BuiltScene b = busy_scene(Geometry::planar, Reconstruction::muscl);
  const double h = b.c.numerics.h_over_spacing * b.c.scene.spacing;
  const Kernel kernel(b.c.numerics.kernel, h);
  Rates tight, wide;
  RateStage a(interaction_options(b.c), kernel, b.c.scene.geometry, b.c.walls);
  a.rebuild(b.s, 0.0, kernel.support() * (1.0 + 1e-9));
  a.evaluate(b.s, 0.0, tight);
  RateStage c(interaction_options(b.c), kernel, b.c.scene.geometry, b.c.walls);
  c.rebuild(b.s, 0.0, kernel.support() * 1.4);
  c.evaluate(b.s, 0.0, wide);
  EXPECT_GT(c.neighbours().entries(), a.neighbours().entries() * 5 / 4);  // the skin is there
  EXPECT_TRUE(c.active().usable);  // the pair pass read the compacted active entries
  expect_same_rates(tight, wide);
}

// A list with more slots in a block than a one-byte active entry can name (a cutoff of
// 3.6 support here; in a run, a ~7× local compression) is not compacted: the pair pass reads
// the whole list and must give the same bits.
TEST(PairPasses, AListTooLongToCompactGivesTheSameBits) {
  BuiltScene b = busy_scene(Geometry::planar, Reconstruction::muscl);
  const double h = b.c.numerics.h_over_spacing * b.c.scene.spacing;
  const Kernel kernel(b.c.numerics.kernel, h);
  Rates tight, huge;
  RateStage a(interaction_options(b.c), kernel, b.c.scene.geometry, b.c.walls);
  a.rebuild(b.s, 0.0, kernel.support() * (1.0 + 1e-9));
  a.evaluate(b.s, 0.0, tight);
  RateStage c(interaction_options(b.c), kernel, b.c.scene.geometry, b.c.walls);
  c.rebuild(b.s, 0.0, kernel.support() * 3.6);
  c.evaluate(b.s, 0.0, huge);
  ASSERT_GT(*std::max_element(c.neighbours().slots.begin(), c.neighbours().slots.end()),
            ActiveNeighbours::kMaxSlots);
  EXPECT_FALSE(c.active().usable);
  expect_same_rates(tight, huge);
}

// Halo rows: the domain x < 0 of the scene owns its particles and sees every particle of the
// other body as a halo copy (packed from the store like owned rows, no local source; images
// of halo rows near the walls included). Its rates must equal the whole scene's.
TEST(PairPasses, HaloCopiesGiveTheWholeSceneRates) {
  for (const Variant& v : kVariants) {
    BuiltScene whole = busy_scene(v.g, v.recon, v.artificial, v.one_material, v.split);
    const double h = whole.c.numerics.h_over_spacing * whole.c.scene.spacing;
    const Kernel kernel(whole.c.numerics.kernel, h);
    const double cutoff = kernel.support() * 1.1;
    RateStage full(interaction_options(whole.c), kernel, whole.c.scene.geometry, whole.c.walls);
    full.rebuild(whole.s, 0.0, cutoff);
    // What an exchange would bring at each call of the hook: the whole scene's gradients of
    // the halo rows as they are then (after the gradient pass; after the partner pass).
    struct Snapshot {
      std::vector<PairRow> rows;
      std::vector<double> plane_colour, body_colour;
    };
    std::vector<Snapshot> at_call;
    Rates all;
    full.evaluate(whole.s, 0.0, all,
                  [&](PairInputs& t) { at_call.push_back({t.rows, t.plane_colour, t.body_colour}); });
    ASSERT_EQ(at_call.size(), interaction_options(whole.c).body_material.empty() ? 1u : 2u);

    // Domain: owned = the left body, halo = the right body (their global ids kept).
    const ParticleStore& S = whole.s;
    ParticleStore dom;
    dom.has_deviator = S.has_deviator;
    dom.has_plastic = S.has_plastic;
    dom.has_damage = S.has_damage;
    std::vector<std::size_t> owned_rows, halo_rows;
    for (std::size_t k = 0; k < S.n_owned; ++k) (S.body[k] == 0 ? owned_rows : halo_rows).push_back(k);
    dom.resize_owned(0);
    for (std::size_t k : owned_rows) dom.add_halo(S, k);
    dom.n_owned = owned_rows.size();
    for (std::size_t k : halo_rows) dom.add_halo(S, k);
    ASSERT_GT(dom.n_halo(), 0u);

    RateStage part(interaction_options(whole.c), kernel, whole.c.scene.geometry, whole.c.walls);
    part.rebuild(dom, 0.0, cutoff);
    // The owner's gradients of the halo rows, as an exchange would bring them (the corrected
    // gradients and the colour gradients of the frictionless contacts), at each call.
    std::size_t call = 0;
    auto halo_gradients = [&](PairInputs& t) {
      ASSERT_LT(call, at_call.size());
      const Snapshot& from = at_call[call++];
      for (std::size_t q = 0; q < halo_rows.size(); ++q) {
        for (std::size_t f = 0; f < PairInputs::kGrads; ++f)
          t.rows[dom.n_owned + q].g[f] = from.rows[halo_rows[q]].g[f];
        for (std::size_t f = 0; f < 2; ++f)
          t.plane_colour[2 * (dom.n_owned + q) + f] = from.plane_colour[2 * halo_rows[q] + f];
        constexpr auto SD = static_cast<std::size_t>(PairInputs::kSlotDoubles);
        for (std::size_t f = 0; t.body_slots && f < SD; ++f)
          t.body_colour[SD * (dom.n_owned + q) + f] = from.body_colour[SD * halo_rows[q] + f];
      }
    };
    Rates mine;
    part.evaluate(dom, 0.0, mine, halo_gradients);
    EXPECT_EQ(call, at_call.size());
    const std::vector<double> Rates::*fields[] = {&Rates::drho, &Rates::ax, &Rates::ay, &Rates::power,
                                                  &Rates::Lxx, &Rates::Lxy, &Rates::Lyx, &Rates::Lyy};
    for (auto f : fields)
      for (std::size_t q = 0; q < owned_rows.size(); ++q)
        ASSERT_EQ((mine.*f)[q], (all.*f)[owned_rows[q]]) << "particle " << owned_rows[q];
  }
}

}  // namespace
}  // namespace shard
