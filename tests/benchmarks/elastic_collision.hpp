#pragma once
// The benchmarks' scalable scene: two equal linear-elastic blocks colliding at ±100 m/s,
// each N/2 particles, aspect 2:1, Δ = 0.1 mm, planar (the tests' elastic_material).
#include <cmath>
#include <cstddef>

#include "../numerics/scenes.hpp"  // the tests' small scenes: one elastic material, rectangles

namespace shard::bench {

inline Case elastic_collision(std::size_t particles,
                              Reconstruction recon = Reconstruction::muscl) {
  using namespace shard::testing;
  Case c = base_case(Geometry::planar, 1e-4, 1.0, {elastic_material()});
  c.numerics.reconstruction = recon;
  const auto side =
      static_cast<double>(std::llround(std::sqrt(static_cast<double>(particles) / 4.0)));
  const double dx = c.scene.spacing;
  c.bodies = {rectangle("left", "elastic", -side * dx, 0, 0, 2 * side * dx, Vec2(100, 0)),
              rectangle("right", "elastic", 0, side * dx, 0, 2 * side * dx, Vec2(-100, 0))};
  return c;
}

}  // namespace shard::bench
