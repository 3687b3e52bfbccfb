#pragma once
// The choices of the interaction sums (method.md §3): reconstruction, limiter, the
// velocity gradient behind the deviator rate, the artificial stress.
#include <vector>

#include "shard/core/types.hpp"

namespace shard {

enum class Reconstruction { first_order, muscl };
enum class Limiter { minmod, van_leer };
/// Which velocity gradient drives the deviator (method.md §6): `gradient` = the
/// kernel-corrected gradient of the particle velocities within the body [choice, changed with
/// evidence, README "Method choices"]; `contact` = method.md §3's L = 2ΣV(v*−v)⊗|W'|n.
enum class DeviatorRate { gradient, contact };

struct InteractionOptions {
  Geometry geometry = Geometry::planar;
  Reconstruction reconstruction = Reconstruction::muscl;
  Limiter limiter = Limiter::minmod;
  double artificial_stress = 0.0;  // Gray–Monaghan ε (0 = off)
  double spacing = 0.0;            // Δ, for the artificial-stress ratio W(r)/W(Δ)
  DeviatorRate deviator_rate = DeviatorRate::gradient;
  /// Material index of each body, given where a scene has contact partners of one material
  /// (a free-slip wall, or two bodies of one material): the gradients then reach across those
  /// contacts (InteractionDriver::partner_gradients). Empty: within a body and its symmetry
  /// images only.
  std::vector<int> body_material;
  /// Whether a row can have more than one other body within its support, i.e. the scene has
  /// three bodies or more: only then are the per-body colour slots (PairInputs::body_colour)
  /// kept; with two bodies every slot would be empty.
  bool body_slots = false;
};

}  // namespace shard
