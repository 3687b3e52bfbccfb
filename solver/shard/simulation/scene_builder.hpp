#pragma once
// Scene building: from a validated Case to particles, materials and probe gauges.
#include <vector>

#include "shard/interaction/options.hpp"
#include "shard/materials/material.hpp"
#include "shard/particles/particle_store.hpp"
#include "shard/scene/case.hpp"
#include "shard/simulation/simulation.hpp"

namespace shard {

/// The interaction options a case asks for (one place, for the solver and the tests). Each
/// body's material index is given where the scene has contact partners of one material — a
/// free-slip, tension-free wall, or two bodies of one material — so that the gradients reach
/// across those contacts (InteractionDriver::partner_gradients).
inline InteractionOptions interaction_options(const Case& c) {
  InteractionOptions o{c.scene.geometry, c.numerics.reconstruction, c.numerics.limiter,
                       c.numerics.artificial_stress, c.scene.spacing, c.numerics.deviator_rate, {}};
  std::vector<int> material;
  bool partners = false;
  for (const WallSpec& w : c.walls) partners = partners || (w.slip && !w.tension);
  for (const BodySpec& b : c.bodies) {
    int m = 0;
    while (m < static_cast<int>(c.materials.size()) && c.materials[static_cast<std::size_t>(m)].name != b.material) ++m;
    for (int other : material) partners = partners || other == m;
    material.push_back(m);
  }
  if (partners) o.body_material = material;
  o.body_slots = c.bodies.size() >= 3;
  return o;
}

/// One Material per body, in body order.
std::vector<Material> build_materials(const Case& c);

/// Fill every body on the lattice (method.md §2, the cell rule of scene/shape.hpp) at the
/// material's reference density with zero energy, the body's velocity, and the EOS state
/// that goes with it. Allocates deviator arrays only if some body has strength, damage arrays only if some
/// body is brittle (DEVELOPERS.md: model only what the scene requires).
void build_particles(const Case& c, const std::vector<Material>& materials, ParticleStore& s,
                     std::vector<BodyInfo>& bodies);

/// Lagrangian gauges (interface.md [[probe]]): the particles within `radius` of `at`, or the
/// single nearest one, restricted to the named body if given.
std::vector<ProbeGauge> build_probes(const Case& c, const ParticleStore& s,
                                     const std::vector<BodyInfo>& bodies);

}  // namespace shard
