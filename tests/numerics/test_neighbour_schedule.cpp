// When the neighbour lists are rebuilt (simulation/neighbour_schedule.hpp): the Verlet
// invariant — while the schedule keeps a list, every pair within the support at a stage
// (the step's start and its half state) was within support + skin at the build — checked by
// brute force on random points moving at random relative velocities, with and without a
// common translation; a common translation (a body moving as a whole) costs no rebuilds; the
// frame lies along the image planes.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "shard/simulation/neighbour_schedule.hpp"

namespace shard {
namespace {

constexpr double kSupport = 1.0, kSkin = 0.2, kDt = 0.05;
// A pair closes by 2 kV kDt = kSkin / 28.25 per step: without the motion to the half state a
// schedule would keep a list one step too long (28 steps, 28.5 × the closing > kSkin).
constexpr double kV = kSkin / (28.25 * 2.0 * kDt);

struct Motion {
  std::size_t builds = 0;
  std::size_t checked_pairs = 0;  // pairs within the support at a stage, all listed
};

// n points in a 12 × `height` box, each at U plus its own velocity ±kV along x (a few % off
// it), constant, for `steps` steps of kDt: pairs that close head-on at twice the largest
// relative speed, the case the bound d_i + d_j is sharp for (in a thin strip, every build has
// such pairs just outside the cutoff). The schedule decides as
// Simulation::advance does (frame from the velocity range at each build, the rest frame where
// that is not faster).
Motion run(const Vec2& U, std::vector<Vec2> normals, int steps, double height = 12.0) {
  std::mt19937_64 gen(7);
  std::uniform_real_distribution<double> along(0.0, 12.0), across(0.0, height), unit(-1.0, 1.0);
  const std::size_t n = 400;
  ParticleStore s;
  s.resize_owned(n);
  for (std::size_t k = 0; k < n; ++k) {
    s.x[k] = along(gen), s.y[k] = across(gen);
    s.vx[k] = U.x() + (k % 2 ? kV : -kV), s.vy[k] = U.y() + 0.003 * unit(gen);
  }
  auto fastest = [&](const Vec2& f) {
    double v = 0;
    for (std::size_t k = 0; k < n; ++k) v = std::max(v, Vec2(s.vx[k] - f.x(), s.vy[k] - f.y()).norm());
    return v;
  };
  NeighbourSchedule sch(kSkin, 0.0, std::move(normals));
  std::vector<double> bx, by;  // positions at the build
  double cutoff = 0;
  Motion m;
  double t = 0;
  for (int step = 0; step < steps; ++step, t += kDt) {
    if (sch.due(s, t, kDt, fastest(sch.frame()))) {
      Vec2 lo(HUGE_VAL, HUGE_VAL), hi(-HUGE_VAL, -HUGE_VAL);
      for (std::size_t k = 0; k < n; ++k) {
        lo = lo.cwiseMin(Vec2(s.vx[k], s.vy[k]));
        hi = hi.cwiseMax(Vec2(s.vx[k], s.vy[k]));
      }
      Vec2 frame = sch.frame_velocity(lo, hi);
      double vrel = fastest(frame);
      if (!(vrel < fastest(Vec2::Zero()))) frame = Vec2::Zero(), vrel = fastest(frame);
      const double skin = sch.skin_for(kDt, vrel);
      sch.built(s, t, skin, frame);
      bx.assign(s.x.begin(), s.x.end());
      by.assign(s.y.begin(), s.y.end());
      cutoff = kSupport + skin;
      ++m.builds;
    }
    // Both stages of this step: x and the half state x + Δt/2 v.
    for (const double tau : {0.0, 0.5 * kDt}) {
      for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = i + 1; j < n; ++j) {
          const double dx = s.x[j] + tau * s.vx[j] - s.x[i] - tau * s.vx[i];
          const double dy = s.y[j] + tau * s.vy[j] - s.y[i] - tau * s.vy[i];
          if (dx * dx + dy * dy >= kSupport * kSupport) continue;
          const double ex = bx[j] - bx[i], ey = by[j] - by[i];
          EXPECT_LT(ex * ex + ey * ey, cutoff * cutoff) << "pair " << i << ", " << j << " unlisted at step " << step;
          ++m.checked_pairs;
        }
    }
    for (std::size_t k = 0; k < n; ++k) s.x[k] += kDt * s.vx[k], s.y[k] += kDt * s.vy[k];
  }
  return m;
}

TEST(NeighbourSchedule, ListsHoldEveryPairWithinTheSupport) {
  const Motion rest = run(Vec2::Zero(), {}, 120);
  // 2 kV τ + kV Δt < kSkin keeps a list for 28 steps: 5 builds in 120 steps (4 to 6 allowed).
  EXPECT_GE(rest.builds, 4u);
  EXPECT_LE(rest.builds, 6u);
  EXPECT_GT(rest.checked_pairs, 10000u);
  // A strip 0.01 wide: pairs within a half step's closing (0.0035) of the cutoff at each build,
  // so a schedule without the motion to the half state fails here.
  run(Vec2::Zero(), {}, 120, 0.01);
}

TEST(NeighbourSchedule, TranslationCostsNoRebuilds) {
  // The same relative motion carried at 40 box lengths per unit time (800 skins per step in the
  // rest frame): the lists still hold, and as many builds as at rest (to one, for the round-off
  // of the larger coordinates at the threshold).
  const Motion rest = run(Vec2::Zero(), {}, 120);
  const Motion moving = run(Vec2(480.0, -150.0), {}, 120);
  EXPECT_NEAR(static_cast<double>(moving.builds), static_cast<double>(rest.builds), 1.0);
  // Along an image plane (the axis y = 0) likewise; across it the frame must stay at rest.
  const Motion along = run(Vec2(480.0, 0.0), {Vec2(0.0, 1.0)}, 120);
  EXPECT_NEAR(static_cast<double>(along.builds), static_cast<double>(rest.builds), 1.0);
}

TEST(NeighbourSchedule, FrameLiesAlongTheImagePlanes) {
  const Vec2 lo(-100.0, -2.0), hi(500.0, 6.0);
  EXPECT_EQ(NeighbourSchedule(kSkin, 0.0, {}).frame_velocity(lo, hi), Vec2(200.0, 2.0));
  // The axis of an axisymmetric scene: along x only.
  EXPECT_EQ(NeighbourSchedule(kSkin, 0.0, {Vec2(0.0, 1.0)}).frame_velocity(lo, hi), Vec2(200.0, 0.0));
  // Two parallel walls (a slab): along them.
  EXPECT_EQ(NeighbourSchedule(kSkin, 0.0, {Vec2(1.0, 0.0), Vec2(-1.0, 0.0)}).frame_velocity(lo, hi),
            Vec2(0.0, 2.0));
  // Crossing planes (the axis and a wall across it, or an oblique wall): at rest.
  EXPECT_EQ(NeighbourSchedule(kSkin, 0.0, {Vec2(0.0, 1.0), Vec2(1.0, 0.0)}).frame_velocity(lo, hi), Vec2::Zero());
  const Vec2 oblique = Vec2(1.0, 1.0).normalized();
  EXPECT_EQ(NeighbourSchedule(kSkin, 0.0, {Vec2(0.0, 1.0), oblique}).frame_velocity(lo, hi), Vec2::Zero());
  // A lone oblique plane: the frame has no component along its normal.
  EXPECT_NEAR(NeighbourSchedule(kSkin, 0.0, {oblique}).frame_velocity(lo, hi).dot(oblique), 0.0, 1e-12);
}

}  // namespace
}  // namespace shard
