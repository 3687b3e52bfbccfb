#include "shard/simulation/neighbour_schedule.hpp"

#include <algorithm>
#include <cmath>

namespace shard {

Vec2 NeighbourSchedule::frame_velocity(const Vec2& lo, const Vec2& hi) const {
  Vec2 u = 0.5 * (lo + hi);
  for (const Vec2& n : normals_) u -= u.dot(n) * n;  // along this plane
  // Planes that cross have no direction in common: removing a later normal's component then
  // brings back one along an earlier normal. Parallel planes (a slab) keep their direction.
  for (const Vec2& n : normals_)
    if (std::fabs(u.dot(n)) > 1e-12 * u.norm()) return Vec2::Zero();
  return u;
}

double NeighbourSchedule::motion_bound(double time, double dt, double vrel) const {
  // Twice (particle and partner) the motion to the half state, plus the images' wall motion
  // (an image moves with twice its wall's speed) since the build, to the end of this step.
  return dt * vrel + 4.0 * wall_speed_ * (time + dt - built_time_);
}

bool NeighbourSchedule::due(const ParticleStore& s, double time, double dt, double vrel) const {
  if (!have_ || x0_.size() != s.n_owned) return true;
  double d2 = 0;
  const std::size_t n = s.n_owned;
  const double sx = frame_.x() * (time - built_time_), sy = frame_.y() * (time - built_time_);
#pragma omp parallel for reduction(max : d2) schedule(static)
  for (std::size_t k = 0; k < n; ++k) {
    const double dx = s.x[k] - x0_[k] - sx, dy = s.y[k] - y0_[k] - sy;
    d2 = std::max(d2, dx * dx + dy * dy);
  }
  return !(2.0 * std::sqrt(d2) + motion_bound(time, dt, vrel) < built_skin_);
}

double NeighbourSchedule::skin_for(double dt, double vrel) const {
  // A step whose own motion exceeds the default skin rebuilds every step with room for it.
  return std::max(skin_, 1.01 * (dt * vrel + 4.0 * wall_speed_ * dt));
}

void NeighbourSchedule::built(const ParticleStore& s, double time, double skin, const Vec2& frame) {
  x0_.assign(s.x.begin(), s.x.begin() + static_cast<std::ptrdiff_t>(s.n_owned));
  y0_.assign(s.y.begin(), s.y.begin() + static_cast<std::ptrdiff_t>(s.n_owned));
  built_time_ = time;
  built_skin_ = skin;
  frame_ = frame;
  have_ = true;
  ++builds_;
}

}  // namespace shard
