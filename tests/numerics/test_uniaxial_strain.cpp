// 1D strain in the strip (method.md §10): with every row alike, v_y = 0 and ∂/∂y = 0, so the
// exact deviator is uniaxial, S_yy = S_zz = −S_xx/2, at every particle and every time — for
// elastic, elastic–plastic and any isotropic strength model alike. This is what the deviator
// rate has to reproduce; the independent answer is the symmetry itself.
//
// numerics.deviator_rate = "gradient" (default) feeds the deviator the corrected velocity
// gradient, which sees ∂v_y/∂y = 0 exactly. With "contact" (method.md §3's L from the
// Riemann contact velocities) the jump terms of the oblique pairs put a lateral strain rate
// into L_yy at the front, which the test reports (and does not assert: it is the documented
// reason for the default, README "Method choices").
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "scenes.hpp"
#include "shard/simulation/simulation.hpp"

namespace shard {
namespace {

using namespace shard::testing;

struct Asymmetry {
  double lateral = 0;  // max |S_yy − S_zz| over the target
  double axial = 0;    // max |S_xx|
};

Asymmetry run(DeviatorRate rate, Reconstruction recon) {
  MaterialParams m = elastic_material("epp");
  m.strength = StrengthKind::von_mises;
  m.yield = 1.0e9;  // yields behind the front: the test covers the return mapping too
  const double dx = 20e-6;
  Case c = base_case(Geometry::planar, dx, 1.0, {m});
  c.numerics.deviator_rate = rate;
  c.numerics.reconstruction = recon;
  c.bodies.push_back(rectangle("flyer", "epp", -1e-3, 0, 0, 3 * dx, Vec2(300, 0)));
  c.bodies.push_back(rectangle("target", "epp", 0, 2e-3, 0, 3 * dx));
  add_strip_walls(c, 3);
  Simulation sim(c);
  const ParticleStore& s = sim.particles();
  Asymmetry a;
  // 0.25 µs: the precursor is 1.4 mm into the target (c_L = 5657 m/s), no release yet.
  while (sim.time() < 0.25e-6) {
    sim.advance(0.25e-6 - sim.time());
    for (std::size_t k = 0; k < s.n_owned; ++k) {
      a.lateral = std::max(a.lateral, std::fabs(s.syy[k] - s.szz[k]));
      a.axial = std::max(a.axial, std::fabs(s.sxx[k]));
    }
  }
  return a;
}

class UniaxialStrain : public ::testing::TestWithParam<Reconstruction> {};

TEST_P(UniaxialStrain, LateralDeviatorsStayEqualWithTheGradientRate) {
  const Asymmetry g = run(DeviatorRate::gradient, GetParam());
  const Asymmetry c = run(DeviatorRate::contact, GetParam());
  std::printf("max |S_yy - S_zz| / max |S_xx|: gradient %.3e, contact %.3e\n",
              g.lateral / g.axial, c.lateral / c.axial);
  ASSERT_GT(g.axial, 0.5e9);  // the wave did arrive and load the deviator
  // Round-off: v_y stays ~1e-13 m/s, so S_yy − S_zz is round-off of sums of size S_xx.
  EXPECT_LT(g.lateral, 1e-9 * g.axial);
}

INSTANTIATE_TEST_SUITE_P(Reconstructions, UniaxialStrain,
                         ::testing::Values(Reconstruction::first_order, Reconstruction::muscl));

}  // namespace
}  // namespace shard
