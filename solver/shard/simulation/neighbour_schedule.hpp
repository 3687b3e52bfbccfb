#pragma once
// When the neighbour lists and the image choice must be rebuilt (method.md §2, Verlet skin).
//
// The lists hold every pair closer than support + skin when they were built. Only the pairs'
// relative motion can bring a pair into the support, so displacements are measured in a frame
// moving at a fixed velocity u (chosen at the build): d_i = |x_i − x_i,build − u (t − t_build)|,
// and |r − r_build| ≤ d_i + d_j whatever u is. A body translating at u (a flyer or a rod in the
// lab frame) then uses up no skin. So a step may reuse the lists if
//   2 (d_max + Δt/2 · max|v − u|) + 2 · 2 |v_wall| (t + Δt − t_build) < skin,
// d_max the largest displacement since the build, Δt/2 · max|v − u| the motion to the half
// state, and the wall term the motion of images across moving walls. An image is the mirror
// R x + b of a particle, so its displacement in the frame is R times the particle's only if
// R u = u: u lies along every image plane (it is zero if two planes cross). Pairs beyond the
// support add nothing and every sum is in key order (neighbour_list.hpp), so the rates do not
// depend on when the lists were built: a restart rebuilds at once and continues bit for bit.
#include <utility>
#include <vector>

#include "shard/core/types.hpp"
#include "shard/particles/particle_store.hpp"

namespace shard {

class NeighbourSchedule {
 public:
  /// `skin` = the default skin width (m); `wall_speed` = the fastest wall; `plane_normals` = the
  /// unit normals of the planes that make images (the walls, the axis).
  NeighbourSchedule(double skin, double wall_speed, std::vector<Vec2> plane_normals)
      : skin_(skin), wall_speed_(wall_speed), normals_(std::move(plane_normals)) {}

  /// The frame velocity for velocities within [lo, hi] (component by component): the middle of
  /// that range, less its components along the image planes' normals.
  Vec2 frame_velocity(const Vec2& lo, const Vec2& hi) const;
  /// The frame of the lists being used (zero before the first build).
  const Vec2& frame() const { return frame_; }

  /// Whether the step from `time` with step bound `dt` needs a rebuild first; `vrel` = the
  /// fastest particle relative to frame().
  bool due(const ParticleStore& s, double time, double dt, double vrel) const;
  /// The skin to build with for that step (`vrel` relative to the new frame): the default, or
  /// more if one step needs it.
  double skin_for(double dt, double vrel) const;
  /// Record a build at `time` with `skin`, displacements from now on measured in `frame`.
  void built(const ParticleStore& s, double time, double skin, const Vec2& frame);

  std::size_t builds() const { return builds_; }
  double skin() const { return built_skin_; }

 private:
  double motion_bound(double time, double dt, double vrel) const;

  double skin_, wall_speed_;
  std::vector<Vec2> normals_;
  Vec2 frame_ = Vec2::Zero();
  double built_skin_ = 0, built_time_ = 0;
  bool have_ = false;
  std::vector<double> x0_, y0_;
  std::size_t builds_ = 0;
};

}  // namespace shard
