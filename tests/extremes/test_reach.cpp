// The reach check (solver/shard/simulation/reach.hpp, issue 6): a particle that leaves every
// body's reach — outside the reach box, or behind a rigid wall — is a numerical failure with
// a diagnosis naming the particle, body, field, value, step and time, and the state stays
// the last good one. The independent answers are the box of the definition, computed here
// by hand from the scene, and the particle the test itself displaced.
#include <gtest/gtest.h>

#include <string>

#include "scenes.hpp"
#include "shard/simulation/reach.hpp"
#include "shard/simulation/simulation.hpp"

namespace shard {
namespace {

using namespace shard::testing;

constexpr double dx = 1e-4;

// Two 1 mm x 0.5 mm blocks, the flyer at 300 m/s, 1 us; walls below (y = 0) optional.
Case two_blocks(bool with_wall) {
  Case c = base_case(Geometry::planar, dx, 1e-6, {elastic_material()});
  c.bodies.push_back(rectangle("flyer", "elastic", -1e-3, 0, 0, 5e-4, Vec2(300, 0)));
  c.bodies.push_back(rectangle("target", "elastic", 0, 1e-3, 0, 5e-4));
  if (with_wall) c.walls.push_back(wall(Vec2(0, 1), Vec2(0, 0)));
  return c;
}

TEST(Reach, BoxIsTheSceneBoxEnlargedByFourTimesExtentPlusTravel) {
  const Reach r(two_blocks(false));
  // bounding box [-1, 1] mm x [0, 0.5] mm, L = 2 mm, v_ref T = 300 m/s x 1 us = 0.3 mm
  const double margin = 4.0 * (2e-3 + 0.3e-3);
  EXPECT_DOUBLE_EQ(r.x_min(), -1e-3 - margin);
  EXPECT_DOUBLE_EQ(r.x_max(), 1e-3 + margin);
  EXPECT_DOUBLE_EQ(r.y_min(), 0.0 - margin);
  EXPECT_DOUBLE_EQ(r.y_max(), 5e-4 + margin);
  double v = 0;
  EXPECT_EQ(r.violation(0.5e-3, 0.2e-3, 0.0, v), nullptr);
  EXPECT_STREQ(r.violation(r.x_max() * 1.001, 0.2e-3, 0.0, v), "x");
  EXPECT_DOUBLE_EQ(v, r.x_max() * 1.001);
  EXPECT_STREQ(r.violation(0.0, r.y_min() - 1e-6, 0.0, v), "y");
}

TEST(Reach, ParticleBehindAWallIsOutOfReach) {
  const Reach r(two_blocks(true));
  double v = 0;
  EXPECT_EQ(r.violation(0.5e-3, 0.0, 0.0, v), nullptr);  // on the plane: still in reach
  EXPECT_STREQ(r.violation(0.5e-3, -1e-7, 0.0, v), "wall[0] distance");
  EXPECT_DOUBLE_EQ(v, -1e-7);
}

TEST(Reach, MovingWallIsTakenAtTheCurrentTime) {
  Case c = two_blocks(false);
  c.walls.push_back(wall(Vec2(1, 0), Vec2(-1.1e-3, 0)));
  c.walls.back().velocity = Vec2(100, 0);  // at t = 1 us the plane is at x = -1.0 mm
  const Reach r(c);
  double v = 0;
  EXPECT_EQ(r.violation(-1.05e-3, 0.2e-3, 0.0, v), nullptr);
  EXPECT_STREQ(r.violation(-1.05e-3, 0.2e-3, 1e-6, v), "wall[0] distance");
  EXPECT_NEAR(v, -0.05e-3, 1e-12);
}

// A particle thrown far outside the box: advance() throws with the diagnosis and keeps the
// last good state.
TEST(Reach, RunawayParticleIsANumericalFailure) {
  Simulation sim(two_blocks(false));
  ParticleStore& s = sim.particles_mutable();
  const std::size_t k = 7;
  const std::int32_t id = s.id[k];
  s.x[k] = 1.0;  // 1 m away from a 2 mm scene
  try {
    sim.advance();
    FAIL() << "no NumericalFailure";
  } catch (const NumericalFailure& e) {
    EXPECT_EQ(e.particle, id);
    EXPECT_EQ(e.body, "flyer");
    EXPECT_EQ(e.field, "x");
    EXPECT_NEAR(e.value, 1.0, 1e-3);
    EXPECT_EQ(e.step, 1);
    EXPECT_GT(e.time, 0.0);
    const std::string what = e.what();
    EXPECT_NE(what.find("particle " + std::to_string(id) + " of body flyer: x = "), std::string::npos) << what;
    EXPECT_NE(what.find("left the reach box"), std::string::npos) << what;
  }
  EXPECT_EQ(sim.step(), 0);
  EXPECT_EQ(sim.particles().x[k], 1.0);  // the state before the failing step
}

TEST(Reach, ParticleThroughAWallIsANumericalFailure) {
  Simulation sim(two_blocks(true));
  ParticleStore& s = sim.particles_mutable();
  const std::size_t k = 3;
  s.y[k] = -0.2 * dx;  // pushed through the wall at y = 0
  try {
    sim.advance();
    FAIL() << "no NumericalFailure";
  } catch (const NumericalFailure& e) {
    EXPECT_EQ(e.particle, s.id[k]);
    EXPECT_EQ(e.field, "wall[0] distance");
    EXPECT_LT(e.value, 0.0);
    EXPECT_NE(std::string(e.what()).find("tunnelled through wall[0]"), std::string::npos) << e.what();
  }
}

// The glass-rod scenes' fragments are far inside the box: the margin there is 0.84 m
// (reach.hpp); checked on the case's own numbers.
TEST(Reach, GlassRodPairMarginIsFarBeyondAnyFragment) {
  Case c = base_case(Geometry::axisymmetric, 1e-4, 20e-6, {elastic_material()});
  c.bodies.push_back(rectangle("left", "elastic", -0.1, 0, 0, 5e-3, Vec2(500, 0)));
  c.bodies.push_back(rectangle("target", "elastic", 0, 0.1, 0, 5e-3));
  const Reach r(c);
  EXPECT_NEAR(r.x_max() - 0.1, 4.0 * (0.2 + 500 * 20e-6), 1e-12);
  // a fragment at 10 km/s (20 x the impact speed) for the whole record stays in reach
  double v = 0;
  EXPECT_EQ(r.violation(0.1 + 1e4 * 20e-6, 2.5e-3, 20e-6, v), nullptr);
}

}  // namespace
}  // namespace shard
