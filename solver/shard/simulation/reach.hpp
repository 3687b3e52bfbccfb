#pragma once
// The reach of a scene: where an owned particle may legitimately be. A particle outside it
// has left every body's reach — it no longer interacts with anything that could bring it
// back — and that is a numerical failure (exit 3), diagnosed by the same health
// check as NaN/Inf and ρ ≤ 0 (simulation.cpp).
//
// Two conditions, both O(1) per particle:
//
//  1. The reach box. B0 = the bounding box of every body's rectangle at t = 0, L = the larger
//     of its width and height, v_ref = the largest initial body or wall speed, T = end_time.
//     The box is B0 enlarged on every side by
//         margin = 4 (L + v_ref T).
//     A fragment that keeps the fastest initial speed travels v_ref T by the end of the run,
//     so a particle outside the box has moved more than 4× as far as that, or more than
//     4 scene extents: contact SPH bounds particle speeds by the impact speed (up to ~2×
//     at a free surface or in a corner jet), so only a runaway particle gets there. For the
//     glass-rod scenes (L = 200 mm, 500 m/s, 20 µs) the margin is 0.84 m; a fragment would
//     need ~42 km/s to reach it.
//
//  2. Walls. A particle on the wrong side of a rigid wall (signed distance to the wall plane
//     at time t, along its normal into the material, below zero) has tunnelled through it:
//     the wall's mirror ghosts are built only for particles on the material side
//     (boundaries/ghosts.cpp), so it would fly on unopposed. A particle exactly on the plane
//     is still accepted.
//
// The axis of an axisymmetric scene needs no check: owned particles are reflected back to
// y ≥ 0.1 h every step (method.md §4).
#include <string>
#include <vector>

#include "shard/core/types.hpp"
#include "shard/scene/case.hpp"

namespace shard {

class Reach {
 public:
  /// The reach of a validated case (body rectangles, velocities, walls, end time).
  explicit Reach(const Case& c);

  /// The violated condition for a particle at (x, y) at time t: its field name ("x", "y", or
  /// "wall[i] distance") with `value` set to the coordinate or the signed wall distance
  /// (m), or nullptr when the particle is within reach.
  const char* violation(double x, double y, double t, double& value) const;

  /// A short explanation of the violation for the diagnosis line (the box or the wall).
  std::string explain(double x, double y, double t) const;

  double x_min() const { return xmin_; }
  double x_max() const { return xmax_; }
  double y_min() const { return ymin_; }
  double y_max() const { return ymax_; }

 private:
  struct Plane {
    Vec2 normal;    // unit, into the material
    Vec2 point0;    // a point on the plane at t = 0
    Vec2 velocity;  // plane velocity
  };
  double xmin_ = 0, xmax_ = 0, ymin_ = 0, ymax_ = 0;
  std::vector<Plane> walls_;
  std::vector<std::string> wall_fields_;  // "wall[i] distance", owned so violation() can point to it
};

}  // namespace shard
