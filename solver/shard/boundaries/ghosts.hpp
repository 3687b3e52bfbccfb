#pragma once
// Mirror ghosts for rigid walls and the axis of symmetry (method.md §4, §5).
//
// Every ghost is an image of one owned particle under an affine map
//   x_g = R x_s + b,   v_g = T v_s + c,   σ_g = R σ_s Rᵀ (S_zz copied),
// where R is a reflection (or a product of two, at corners where two non-parallel planes
// meet), T = R for free slip and the axis, T = −I for no slip; c carries the wall velocity.
// This reproduces the Riemann solution against an infinitely stiff wall: for a particle
// and its own image u* = 0 (free slip also τ* = 0), and on the axis u* = 0, τ* = 0.
#include <vector>

#include "shard/core/types.hpp"
#include "shard/interaction/contact_rule.hpp"
#include "shard/interaction/particle_view.hpp"
#include "shard/particles/particle_store.hpp"
#include "shard/scene/case.hpp"

namespace shard {

struct MirrorPlane {
  Vec2 normal;    // unit, into the material
  Vec2 point0;    // a point on the plane at t = 0
  Vec2 velocity;  // plane velocity
  bool slip = true;
  bool tension = true;  // holds tension (axis, symmetry planes) or releases (contact walls)
  GhostKind kind = GhostKind::wall;
  int wall = -1;
};

struct GhostTransform {
  Mat2 R = Mat2::Identity();
  Vec2 b = Vec2::Zero();
  Mat2 T = Mat2::Identity();
  Vec2 c = Vec2::Zero();
  ContactRule rule = ContactRule::bonded;  // how contacts with this image behave
};

class Boundaries {
 public:
  Boundaries(Geometry g, const std::vector<WallSpec>& walls);

  /// Drop and recreate all ghosts of owned particles within `reach` of a plane (plus corner
  /// images of images across non-parallel planes). Called when the pair list is rebuilt.
  void rebuild(ParticleStore& s, double time, double reach);
  /// Copy the current owned state into the ghosts (every stage).
  void refresh(ParticleStore& s, double time) const;
  /// Map the owned particles' gradients onto their ghosts (∇v_g = T ∇v Rᵀ, and likewise for σ).
  void refresh_gradients(const ParticleStore& s, std::vector<FieldGradients>& g) const;

  /// Contact rule with ghost g (store index), method.md §5: the axis and walls that hold
  /// tension are symmetry planes (bonded); other free-slip walls are frictionless contacts
  /// (sliding), no-slip walls carry shear but no tension. With these rules one body on a
  /// free-slip wall is exactly the mirrored half of two bodies colliding.
  ContactRule contact_rule(const ParticleStore& s, std::size_t g) const {
    return transforms_[g - s.n_owned].rule;
  }
  const std::vector<MirrorPlane>& planes() const { return planes_; }
  /// Ghost g's (store index) transform from its source (pair_vector.hpp).
  const GhostTransform& transform(const ParticleStore& s, std::size_t g) const {
    return transforms_[g - s.n_owned];
  }

  /// Axis regularisation (method.md §4): reflect owned particles closer than y_min to the
  /// axis back to y_min + (y_min − y) with outward radial velocity.
  void reflect_axis(ParticleStore& s, double y_min) const;

 private:
  Geometry geometry_;
  std::vector<MirrorPlane> planes_;
  std::vector<GhostTransform> transforms_;  // one per ghost
  static GhostTransform plane_transform(const MirrorPlane& p, double time);
};

}  // namespace shard
