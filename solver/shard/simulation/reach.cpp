#include "shard/simulation/reach.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace shard {

Reach::Reach(const Case& c) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  double x0 = inf, x1 = -inf, y0 = inf, y1 = -inf, v_ref = 0;
  for (const BodySpec& b : c.bodies) {
    x0 = std::min({x0, b.x0, b.x1});
    x1 = std::max({x1, b.x0, b.x1});
    y0 = std::min({y0, b.y0, b.y1});
    y1 = std::max({y1, b.y0, b.y1});
    v_ref = std::max(v_ref, b.velocity.norm());
  }
  for (const WallSpec& w : c.walls) v_ref = std::max(v_ref, w.velocity.norm());
  if (c.bodies.empty()) x0 = x1 = y0 = y1 = 0;
  const double extent = std::max(x1 - x0, y1 - y0);
  // Factor 4: see reach.hpp (4× the farthest a particle at the fastest initial speed goes).
  const double margin = 4.0 * (extent + v_ref * c.scene.end_time);
  xmin_ = x0 - margin;
  xmax_ = x1 + margin;
  ymin_ = y0 - margin;
  ymax_ = y1 + margin;
  for (std::size_t i = 0; i < c.walls.size(); ++i) {
    walls_.push_back(Plane{c.walls[i].normal.normalized(), c.walls[i].point, c.walls[i].velocity});
    wall_fields_.push_back("wall[" + std::to_string(i) + "] distance");
  }
}

const char* Reach::violation(double x, double y, double t, double& value) const {
  if (x < xmin_ || x > xmax_) {
    value = x;
    return "x";
  }
  if (y < ymin_ || y > ymax_) {
    value = y;
    return "y";
  }
  for (std::size_t i = 0; i < walls_.size(); ++i) {
    const Plane& w = walls_[i];
    const double d = (Vec2(x, y) - (w.point0 + t * w.velocity)).dot(w.normal);
    if (d < 0.0) {
      value = d;
      return wall_fields_[i].c_str();
    }
  }
  return nullptr;
}

std::string Reach::explain(double x, double y, double t) const {
  std::ostringstream s;
  s.precision(6);
  double value = 0;
  const char* field = violation(x, y, t, value);
  if (!field) return "";
  if (field[0] == 'x' || field[0] == 'y')
    s << "left the reach box x in [" << xmin_ << ", " << xmax_ << "] m, y in [" << ymin_ << ", "
      << ymax_ << "] m";
  else
    s << "tunnelled through " << std::string(field).substr(0, std::string(field).find(' '));
  return s.str();
}

}  // namespace shard
