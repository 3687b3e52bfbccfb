#pragma once
// Evaluate the rates of a freshly built scene once, without integrating: the building
// blocks Simulation uses (lattice fill, ghosts, pair list, interaction driver).
#include "shard/boundaries/ghosts.hpp"
#include "shard/interaction/rates.hpp"
#include "shard/kernels/kernel.hpp"
#include "shard/particles/cell_list.hpp"
#include "shard/simulation/scene_builder.hpp"

namespace shard::testing {

struct BuiltScene {
  Case c;
  std::vector<Material> materials;
  std::vector<BodyInfo> bodies;
  ParticleStore s;
};

inline BuiltScene build(const Case& c) {
  BuiltScene b{c, build_materials(c), {}, {}};
  build_particles(b.c, b.materials, b.s, b.bodies);
  return b;
}

/// Rates of the store's current state (owned particles). `edit` may change the owned
/// state (velocity field, pressure) before ghosts are made.
inline Rates evaluate(BuiltScene& b) {
  const double h = b.c.numerics.h_over_spacing * b.c.scene.spacing;
  const Kernel kernel(b.c.numerics.kernel, h);
  Boundaries walls(b.c.scene.geometry, b.c.walls);
  walls.rebuild(b.s, 0.0, kernel.support() * 1.1);
  PairList pairs;
  build_pair_list(b.s, kernel.support() * 1.1, pairs);
  InteractionDriver drv(interaction_options(b.c), kernel);
  Rates r;
  drv.compute(b.s, pairs, walls, r);
  b.s.clear_ghosts();
  return r;
}

}  // namespace shard::testing
