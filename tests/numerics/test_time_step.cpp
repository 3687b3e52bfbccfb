// The time-step vote (integration/time_step.hpp, method.md §8): Δt = min over the owned
// particles of C_cfl h/(c_L + |v|) and 0.25 sqrt(h/|a|), |a| of the total acceleration (the
// hoop terms included), the first particle attaining it, CFL before acceleration at one
// particle — checked against a direct evaluation of those formulas, for row counts that are
// not a multiple of the SIMD width, ties, a NaN speed and 1 or 2 threads.
#include <gtest/gtest.h>

#include <omp.h>

#include <cmath>
#include <limits>
#include <random>

#include "shard/integration/time_step.hpp"
#include "shard/interaction/rates.hpp"

namespace shard {
namespace {

constexpr double kH = 1.5e-4, kCfl = 0.3;

struct Scene {
  ParticleStore s;
  Rates r;
};

Scene random_scene(std::size_t n, bool hoop, std::uint64_t seed) {
  std::mt19937_64 gen(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Scene sc;
  sc.s.resize_owned(n);
  sc.r.resize(n, hoop);
  for (std::size_t k = 0; k < n; ++k) {
    sc.s.cL[k] = 5000.0 + 500.0 * u(gen);
    sc.s.vx[k] = 300.0 * u(gen);
    sc.s.vy[k] = 300.0 * u(gen);
    sc.r.ax[k] = 1e9 * u(gen);
    sc.r.ay[k] = 1e9 * u(gen);
    if (hoop) sc.r.hx[k] = 1e8 * u(gen), sc.r.hy[k] = 1e8 * u(gen);
  }
  return sc;
}

// The formulas of time_step.hpp, particle by particle in row order.
StepVote direct(const Scene& sc) {
  StepVote v;
  v.dt = std::numeric_limits<double>::infinity();
  bool found = false;
  for (std::size_t k = 0; k < sc.s.n_owned; ++k) {
    const double c = kCfl * kH / (sc.s.cL[k] + std::hypot(sc.s.vx[k], sc.s.vy[k]));
    const double a = 0.25 * std::sqrt(kH / sc.r.acceleration(k).norm());
    if (c < v.dt) v = {c, k, StepVote::Bound::cfl}, found = true;
    if (a < v.dt) v = {a, k, StepVote::Bound::acceleration}, found = true;
  }
  if (!found) v.particle = 0;
  return v;
}

void expect_vote(const Scene& sc, const StepVote& want, const char* what) {
  for (int threads : {1, 2}) {
    omp_set_num_threads(threads);
    const StepVote got = stable_time_step(sc.s, sc.r, kH, kCfl);
    // The direct evaluation uses hypot for |v| (the vote squares and adds): the same minimum to
    // a few ulps, the same particle and bound.
    EXPECT_NEAR(got.dt, want.dt, 1e-14 * want.dt) << what << ", " << threads << " thread(s)";
    EXPECT_EQ(got.particle, want.particle) << what << ", " << threads << " thread(s)";
    EXPECT_EQ(got.bound, want.bound) << what << ", " << threads << " thread(s)";
  }
}

TEST(TimeStep, VoteMatchesTheFormulas) {
  for (bool hoop : {false, true})
    for (std::size_t n : {1u, 7u, 37u, 1000u}) {
      Scene sc = random_scene(n, hoop, 11 + n);
      expect_vote(sc, direct(sc), hoop ? "axisymmetric" : "planar");
      // Make the acceleration bound win at a late row (past every whole pack).
      sc.r.ax[n - 1] = 1e14;
      expect_vote(sc, direct(sc), "acceleration at the last row");
      EXPECT_EQ(stable_time_step(sc.s, sc.r, kH, kCfl).bound, StepVote::Bound::acceleration);
    }
}

TEST(TimeStep, HoopTermsCountInTheAcceleration) {
  Scene sc = random_scene(37, true, 5);
  for (std::size_t k = 0; k < 37; ++k) sc.r.ax[k] = sc.r.ay[k] = 0.0;
  sc.r.hy[20] = 1e15;  // only the hoop term accelerates row 20, enough to set the step
  const StepVote v = stable_time_step(sc.s, sc.r, kH, kCfl);
  EXPECT_EQ(v.particle, 20u);
  EXPECT_EQ(v.bound, StepVote::Bound::acceleration);
  EXPECT_DOUBLE_EQ(v.dt, 0.25 * std::sqrt(kH / 1e15));
}

TEST(TimeStep, TiesGoToTheFirstParticleAndToTheCflBound) {
  Scene sc = random_scene(37, false, 3);
  for (std::size_t k = 0; k < 37; ++k) sc.s.vx[k] = sc.s.vy[k] = 0.0, sc.s.cL[k] = 5000.0;
  for (std::size_t k = 0; k < 37; ++k) sc.r.ax[k] = sc.r.ay[k] = 0.0;
  // Rows 9 and 30 are equally fast; row 30 also ties on acceleration.
  sc.s.cL[9] = sc.s.cL[30] = 8000.0;
  const double c = kCfl * kH / 8000.0;
  auto bound = [](double a) { return 0.25 * std::sqrt(kH / a); };
  double a = kH / (16.0 * c * c);  // 0.25 sqrt(h/a) = c, to the last bit after a few nudges
  for (int i = 0; i < 64 && bound(a) != c; ++i) a = std::nextafter(a, bound(a) < c ? 0.0 : HUGE_VAL);
  ASSERT_EQ(bound(a), c);
  sc.r.ax[30] = a;
  StepVote v = stable_time_step(sc.s, sc.r, kH, kCfl);
  EXPECT_EQ(v.particle, 9u);
  EXPECT_EQ(v.bound, StepVote::Bound::cfl);
  sc.s.cL[9] = 5000.0;  // now row 30 alone, with both bounds equal: CFL first
  v = stable_time_step(sc.s, sc.r, kH, kCfl);
  EXPECT_EQ(v.particle, 30u);
  EXPECT_EQ(v.bound, StepVote::Bound::cfl);
}

TEST(TimeStep, NanSpeedGivesNoBoundAndNoParticleMeansNone) {
  Scene sc = random_scene(37, false, 9);
  sc.s.vx[4] = std::numeric_limits<double>::quiet_NaN();  // no CFL bound from a NaN speed
  sc.r.ax[4] = 1e14;                                      // but its acceleration bound stands
  const StepVote v = stable_time_step(sc.s, sc.r, kH, kCfl);
  EXPECT_EQ(v.particle, 4u);
  EXPECT_EQ(v.bound, StepVote::Bound::acceleration);
  const Scene none = random_scene(0, false, 1);
  const StepVote w = stable_time_step(none.s, none.r, kH, kCfl);
  EXPECT_TRUE(std::isinf(w.dt));
  EXPECT_EQ(w.particle, 0u);
}

}  // namespace
}  // namespace shard
