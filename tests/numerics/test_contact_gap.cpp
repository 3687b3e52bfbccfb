// Inter-body non-penetration (interaction/contact_gap.hpp, numerics.contact_gap).
//
// 1. The impulse is a perfectly inelastic collision along the line of centres: the answer is
//    the textbook one (normal relative velocity → 0, tangential unchanged, momentum kept,
//    ½ μ w² moved from kinetic to internal energy), checked to round-off.
// 2. It acts only where it should: pairs of the same body, separating pairs, and pairs
//    beyond the distance (which shrinks with the cells' compression) are left alone.
// 3. Scene: two identical blocks meeting head-on at twice their bulk sound speed. In the
//    centre-of-mass frame mirror symmetry makes x = 0 the interface for all time (exact), so
//    no particle of the left block may ever reach x > 0. With the Riemann contact alone the
//    first columns pass through each other (the control run, which must fail the same
//    check); with the constraint they do not, and Σ m (e + v²/2) stays at round-off.
// 4. Walls: the constraint against a rigid wall is the pair constraint with the particle's
//    mirror image (method.md: a wall is a contact with the mirrored body), so the particle
//    must come out of it exactly as out of the pair impulse with its image, and only when
//    the image is within the gap and approaching (a moving wall's velocity included).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "scenes.hpp"
#include "shard/interaction/contact_gap.hpp"
#include "shard/particles/neighbour_list.hpp"
#include "shard/simulation/simulation.hpp"

namespace shard {
namespace {

using namespace shard::testing;

constexpr double kDx = 1e-4;
constexpr double kRho0 = 2500.0;

/// Two owned particles, planar, of bodies b0 and b1, at rest density unless told.
ParticleStore two_particles(int b0, int b1, double r, double rho = kRho0) {
  ParticleStore s;
  s.resize_owned(2);
  const double m[2] = {kRho0 * kDx * kDx, 1.5 * kRho0 * kDx * kDx};  // unequal masses
  for (std::size_t k = 0; k < 2; ++k) {
    s.mass[k] = m[k];
    s.rho[k] = rho;
    s.e[k] = 1e3 * static_cast<double>(k + 1);
    s.id[k] = static_cast<std::int32_t>(k);
  }
  s.body[0] = b0;
  s.body[1] = b1;
  // Line of centres at 30° to x; j approaches i along it and also slides across it.
  const double c = std::cos(M_PI / 6), sn = std::sin(M_PI / 6);
  s.x[0] = 0, s.y[0] = 0;
  s.x[1] = r * c, s.y[1] = r * sn;
  s.vx[0] = 100, s.vy[0] = 20;
  s.vx[1] = -900 * c + 300 * sn, s.vy[1] = -900 * sn - 300 * c;  // −900 n − 300 t
  return s;
}

/// The neighbour lists of the two particles: each other's neighbour; particle 0 has the lower
/// key, so the pair is taken from particle 0.
NeighbourList the_pair() {
  NeighbourList l;
  l.n_owned = 2;
  l.count = {1, 1};
  l.lower = {0.0, 1.0};
  l.slots = {1};
  l.offset = {0, NeighbourList::kBlock};
  l.index.assign(NeighbourList::kBlock, -1);
  l.index[0] = 1;
  l.index[1] = 0;
  return l;
}

double energy(const ParticleStore& s) {
  double E = 0;
  for (std::size_t k = 0; k < s.n_owned; ++k)
    E += s.mass[k] * (s.e[k] + 0.5 * (s.vx[k] * s.vx[k] + s.vy[k] * s.vy[k]));
  return E;
}

const ContactGap kGap{0.5, kDx, false};

TEST(ContactGap, InelasticCollisionAlongTheLineOfCentres) {
  ParticleStore s = two_particles(0, 1, 0.3 * kDx);  // limit 0.5 Δ at rest density
  const ParticleStore before = s;
  ASSERT_EQ(enforce_contact_gap(s, the_pair(), kGap), 1u);
  const double c = std::cos(M_PI / 6), sn = std::sin(M_PI / 6);
  auto normal = [&](const ParticleStore& p) {
    return (p.vx[1] - p.vx[0]) * c + (p.vy[1] - p.vy[0]) * sn;
  };
  auto tangential = [&](const ParticleStore& p) {
    return -(p.vx[1] - p.vx[0]) * sn + (p.vy[1] - p.vy[0]) * c;
  };
  const double w = normal(before);
  ASSERT_LT(w, 0.0);
  // Tolerances: a few ulps of the ~1e3 m/s velocities and of the energies.
  EXPECT_NEAR(normal(s), 0.0, 1e-12 * std::fabs(w));
  EXPECT_NEAR(tangential(s), tangential(before), 1e-12 * std::fabs(w));
  for (auto comp : {&ParticleStore::vx, &ParticleStore::vy}) {
    const double p0 = before.mass[0] * (before.*comp)[0] + before.mass[1] * (before.*comp)[1];
    const double p1 = s.mass[0] * (s.*comp)[0] + s.mass[1] * (s.*comp)[1];
    EXPECT_NEAR(p1, p0, 1e-14 * before.mass[1] * std::fabs(w));
  }
  const double mu = s.mass[0] * s.mass[1] / (s.mass[0] + s.mass[1]);
  const double heat = s.mass[0] * (s.e[0] - before.e[0]) + s.mass[1] * (s.e[1] - before.e[1]);
  EXPECT_NEAR(heat, 0.5 * mu * w * w, 1e-12 * 0.5 * mu * w * w);
  EXPECT_NEAR(energy(s), energy(before), 1e-14 * energy(before));
  // The same specific heating for both (contact_gap.hpp).
  EXPECT_DOUBLE_EQ(s.e[0] - before.e[0], s.e[1] - before.e[1]);
}

TEST(ContactGap, LeavesOtherPairsAlone) {
  auto untouched = [](ParticleStore s, const ContactGap& g) {
    const ParticleStore before = s;
    const std::size_t n = enforce_contact_gap(s, the_pair(), g);
    return n == 0 && s.vx == before.vx && s.vy == before.vy && s.e == before.e;
  };
  EXPECT_TRUE(untouched(two_particles(0, 0, 0.3 * kDx), kGap));  // same body: the Riemann contact's
  EXPECT_TRUE(untouched(two_particles(0, 1, 0.6 * kDx), kGap));  // beyond 0.5 Δ
  // Compressed to 2 ρ0: the cells (areas Δ²/2 and 0.75 Δ²) are 0.5 Δ and 0.75 Δ wide along
  // the load, touching at 0.625 Δ, so the limit is 0.3125 Δ.
  EXPECT_TRUE(untouched(two_particles(0, 1, 0.33 * kDx, 2 * kRho0), kGap));
  EXPECT_FALSE(untouched(two_particles(0, 1, 0.29 * kDx, 2 * kRho0), kGap));
  ParticleStore sep = two_particles(0, 1, 0.3 * kDx);  // separating: nothing to stop
  sep.vx[1] = -sep.vx[1] + 2 * sep.vx[0];
  sep.vy[1] = -sep.vy[1] + 2 * sep.vy[0];
  EXPECT_TRUE(untouched(sep, kGap));
  EXPECT_TRUE(untouched(two_particles(0, 1, 0.3 * kDx), ContactGap{0.0, kDx, false}));  // off
  // Axisymmetric: ring mass 2π y ρ A, so the same cell at y = 1 mm is Δ wide at ρ0.
  ParticleStore ring = two_particles(0, 1, 0.45 * kDx);
  for (std::size_t k = 0; k < 2; ++k) {
    ring.y[k] += 1e-3;
    ring.mass[k] *= 2 * M_PI * ring.y[k];
  }
  EXPECT_FALSE(untouched(ring, ContactGap{0.5, kDx, true}));
}

// enforce_contact_gap reads only the lists of rows near another body's bounding box (a
// candidate is closer than fraction × Δ); it must apply exactly the impulses of the plain
// sweep the header describes — every row's lower-key neighbours, in row and key order —
// bit for bit: three blocks of three bodies, two pressed together along a jittered
// interface (candidates), one far off, with a row of a fourth body at the corner of one.
TEST(ContactGap, BoundingBoxesSkipOnlyRowsWithoutCandidates) {
  ParticleStore s;
  const int n_side = 12;
  std::vector<std::array<double, 3>> pts;  // x, y, body
  for (int a = 0; a < n_side; ++a)
    for (int b = 0; b < n_side; ++b) {
      const double jitter = 0.05 * kDx * std::sin(1.7 * a + 2.3 * b);
      pts.push_back({(a + 0.5) * kDx + jitter, (b + 0.5) * kDx, 0});
      pts.push_back({(n_side + a - 0.2) * kDx - jitter, (b + 0.8) * kDx, 1});
      pts.push_back({(a + 0.5) * kDx + 1e-2, (b + 0.5) * kDx, 2});
    }
  // 0.35 Δ diagonally off body 1's top-right particle, outside its box in x and in y
  pts.push_back({(2 * n_side - 1.2 + 0.25) * kDx, (n_side - 0.2 + 0.25) * kDx, 3});
  s.resize_owned(pts.size());
  std::vector<std::int64_t> key(pts.size());
  for (std::size_t k = 0; k < pts.size(); ++k) {
    s.x[k] = pts[k][0];
    s.y[k] = pts[k][1];
    s.body[k] = static_cast<std::int32_t>(pts[k][2]);
    s.mass[k] = kRho0 * kDx * kDx;
    s.rho[k] = kRho0;
    s.e[k] = 0.0;
    s.id[k] = static_cast<std::int32_t>(k);
    s.vx[k] = s.body[k] == 0 ? 50.0 : -50.0;
    s.vy[k] = 10.0 * std::cos(3.1 * static_cast<double>(k));
    key[k] = static_cast<std::int64_t>(k);
  }
  s.vx.back() = s.vy.back() = -300.0;  // the corner row runs into body 1
  NeighbourList list;
  NeighbourWorkspace work;
  build_neighbour_list(s.x.data(), s.y.data(), key.data(), s.n_owned, s.n_owned, 2.0 * kDx,
                       static_cast<std::int32_t>(s.n_owned), list, work);
  const ParticleStore start = s;
  ParticleStore plain = s;
  std::size_t expected = 0;
  for (std::size_t i = 0; i < plain.n_owned; ++i)
    for (int q = static_cast<int>(list.lower[i]); q < list.count[i]; ++q) {
      const auto j = static_cast<std::size_t>(list.neighbour(i, q));
      if (contact_gap_candidate(plain, i, j, kGap) && contact_gap_impulse(plain, i, j, kGap)) ++expected;
    }
  ASSERT_GE(expected, static_cast<std::size_t>(n_side / 2));  // the interface is in contact
  ASSERT_NE(plain.vx.back(), start.vx.back());                 // and so is the corner row
  EXPECT_EQ(enforce_contact_gap(s, list, kGap), expected);
  EXPECT_EQ(s.vx, plain.vx);
  EXPECT_EQ(s.vy, plain.vy);
  EXPECT_EQ(s.e, plain.e);
}

/// Particle 0 of two_particles() near a wall through the origin with unit normal n, at
/// distance d along it, and the wall (at rest unless told).
std::vector<WallSpec> wall_at(const Vec2& n, const Vec2& v = Vec2::Zero()) {
  WallSpec w;
  w.normal = n;
  w.point = Vec2::Zero();
  w.velocity = v;
  return {w};
}

TEST(WallGap, IsThePairImpulseWithTheMirrorImage) {
  const Vec2 n(std::cos(0.4), std::sin(0.4));
  for (const Vec2& vw : {Vec2(0, 0), Vec2(30, -70)}) {
    ParticleStore s = two_particles(0, 1, kDx);
    s.n_owned = 1;  // particle 0 only; it sits 0.1 Δ in front of the wall, moving into it
    s.x[0] = 0.1 * kDx * n.x(), s.y[0] = 0.1 * kDx * n.y();
    s.vx[0] = -400 * n.x() + 150 * n.y() + vw.x(), s.vy[0] = -400 * n.y() - 150 * n.x() + vw.y();
    // The mirror pair: particle 0 and its image across the wall (same mass and state, the
    // reflected velocity about the wall's), as two bodies.
    ParticleStore pair = two_particles(0, 1, kDx);
    pair.mass[1] = pair.mass[0];
    pair.rho[1] = pair.rho[0];
    pair.e[1] = pair.e[0] = s.e[0];
    pair.x[0] = s.x[0], pair.y[0] = s.y[0], pair.vx[0] = s.vx[0], pair.vy[0] = s.vy[0];
    const Vec2 x(s.x[0], s.y[0]), v(s.vx[0], s.vy[0]);
    const Vec2 xi = x - 2 * x.dot(n) * n, vi = v - 2 * (v - vw).dot(n) * n;
    pair.x[1] = xi.x(), pair.y[1] = xi.y(), pair.vx[1] = vi.x(), pair.vy[1] = vi.y();
    ASSERT_TRUE(contact_gap_candidate(pair, 0, 1, kGap));
    ASSERT_TRUE(contact_gap_impulse(pair, 0, 1, kGap));
    ASSERT_EQ(enforce_wall_gap(s, wall_at(n, vw), 0.0, kGap), 1u);
    // Tolerance: a few ulps of the ~400 m/s velocities and of the ~1e3 J/kg energy.
    EXPECT_NEAR(s.vx[0], pair.vx[0], 1e-12 * 400);
    EXPECT_NEAR(s.vy[0], pair.vy[0], 1e-12 * 400);
    EXPECT_NEAR(s.e[0], pair.e[0], 1e-12 * pair.e[0]);
    EXPECT_NEAR((Vec2(s.vx[0], s.vy[0]) - vw).dot(n), 0.0, 1e-12 * 400);  // no approach left
  }
}

TEST(WallGap, LeavesAloneWhatIsNotApproachingWithinTheGap) {
  const Vec2 n(0, 1);
  auto untouched = [&](double d, double vy, const Vec2& vw = Vec2::Zero()) {
    ParticleStore s = two_particles(0, 1, kDx);
    s.n_owned = 1;
    s.x[0] = 0, s.y[0] = d * kDx, s.vx[0] = 50, s.vy[0] = vy;
    const ParticleStore before = s;
    return enforce_wall_gap(s, wall_at(n, vw), 0.0, kGap) == 0 && s.vx == before.vx &&
           s.vy == before.vy && s.e == before.e;
  };
  EXPECT_FALSE(untouched(0.2, -10));   // the image at 0.4 Δ < 0.5 Δ: stopped
  EXPECT_TRUE(untouched(0.3, -10));    // the image at 0.6 Δ: beyond the gap
  EXPECT_TRUE(untouched(0.2, +10));    // leaving the wall
  EXPECT_TRUE(untouched(0.2, -10, Vec2(0, -20)));  // the wall recedes faster than it comes
  EXPECT_FALSE(untouched(0.2, 0, Vec2(0, 5)));     // a wall moving into a particle at rest
}

/// Left and right blocks of a hydrodynamic linear solid (c = √(K/ρ0) = 4 km/s), meeting at
/// ±v. Returns the largest x reached by a left-block particle over the run, in Δ, and the
/// relative energy error.
struct HeadOn {
  double max_left_x = -1e300, energy_error = 0;
  std::size_t impulses = 0;
};

HeadOn head_on(double gap) {
  const double v = 4000.0, L = 12 * kDx, W = 8 * kDx;
  const double end = 2.0 * L / 4000.0;
  Case c = base_case(Geometry::planar, kDx, end, {hydro_material()});
  c.numerics.contact_gap = gap;
  c.bodies.push_back(rectangle("left", "hydro", -L, 0, 0, W, Vec2(v, 0)));
  c.bodies.push_back(rectangle("right", "hydro", 0, L, 0, W, Vec2(-v, 0)));
  Simulation sim(c);
  HeadOn r;
  const double e0 = energy(sim.particles());
  const BodyInfo left = sim.bodies()[0];
  while (sim.time() < end * (1 - 1e-12)) {
    sim.advance(end - sim.time());
    const ParticleStore& s = sim.particles();
    for (std::size_t k = left.first; k < left.first + left.count; ++k)
      r.max_left_x = std::fmax(r.max_left_x, s.x[k] / kDx);
    r.energy_error = std::fmax(r.energy_error, std::fabs(energy(s) - e0) / e0);
  }
  r.impulses = sim.contact_impulses();
  std::printf("contact_gap %.2f: max x of the left block %.3f dx, energy error %.2e, %zu impulses\n",
              gap, r.max_left_x, r.energy_error, r.impulses);
  return r;
}

TEST(ContactGap, HeadOnImpactAtTwiceTheSoundSpeedStaysOnItsSide) {
  const HeadOn with = head_on(0.5);
  EXPECT_GT(with.impulses, 0u);
  EXPECT_LT(with.max_left_x, 0.0);  // exact: the symmetry plane x = 0 is the interface
  // Round-off: the README's energy-exact stepping, ~30 ε per step over a few hundred steps.
  EXPECT_LT(with.energy_error, 1e-12);
  // Control: the Riemann contact alone lets the first columns cross, so the check can fail.
  const HeadOn without = head_on(0.0);
  EXPECT_EQ(without.impulses, 0u);
  EXPECT_GT(without.max_left_x, 0.0);
}

}  // namespace
}  // namespace shard
