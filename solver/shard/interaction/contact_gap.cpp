// Inter-body non-penetration impulses (contact_gap.hpp).
#include "shard/interaction/contact_gap.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <vector>

namespace shard {

namespace {

/// Width of a particle's cell along its compression: in-plane area / Δ, at most Δ.
double cell_width(const ParticleStore& s, std::size_t k, const ContactGap& g) {
  double area = s.mass[k] / s.rho[k];
  if (g.axisymmetric) area /= 2.0 * std::numbers::pi * s.y[k];
  return std::min(g.spacing, area / g.spacing);
}

}  // namespace

bool contact_gap_candidate(const ParticleStore& s, std::size_t i, std::size_t j, const ContactGap& g) {
  if (s.body[i] == s.body[j]) return false;
  const double dx = s.x[j] - s.x[i], dy = s.y[j] - s.y[i];
  const double r = std::hypot(dx, dy);
  const double limit = g.fraction * 0.5 * (cell_width(s, i, g) + cell_width(s, j, g));
  return r < limit && r != 0.0;
}

bool contact_gap_impulse(ParticleStore& s, std::size_t i, std::size_t j, const ContactGap& g) {
  const double dx = s.x[j] - s.x[i], dy = s.y[j] - s.y[i];
  const double r = std::hypot(dx, dy);
  const double nx = dx / r, ny = dy / r;
  const double w = (s.vx[j] - s.vx[i]) * nx + (s.vy[j] - s.vy[i]) * ny;
  if (!(w < 0.0)) return false;  // separating or sliding: nothing to stop
  const double mi = s.mass[i], mj = s.mass[j];
  const double mu = mi * mj / (mi + mj);
  // Impulse J = μ w n on i, −J on j: the normal relative velocity becomes zero.
  s.vx[i] += mu / mi * w * nx;
  s.vy[i] += mu / mi * w * ny;
  s.vx[j] -= mu / mj * w * nx;
  s.vy[j] -= mu / mj * w * ny;
  const double de = 0.5 * mu * w * w / (mi + mj);  // ½ μ w², the same J/kg to each
  s.e[i] += de;
  s.e[j] += de;
  return true;
}

std::size_t enforce_wall_gap(ParticleStore& s, const std::vector<WallSpec>& walls, double time,
                             const ContactGap& g) {
  if (!(g.fraction > 0.0) || walls.empty()) return 0;
  std::size_t impulses = 0;
  // Wall by wall (a particle in a corner meets them in list order either way).
  for (const WallSpec& wall : walls) {
    const Vec2 n = wall.normal.normalized(), at = wall.point + time * wall.velocity;
#pragma omp parallel for reduction(+ : impulses) schedule(static)
    for (std::size_t k = 0; k < s.n_owned; ++k) {
      const double d = (Vec2(s.x[k], s.y[k]) - at).dot(n);
      if (!(2.0 * d < g.fraction * cell_width(s, k, g))) continue;  // image beyond the gap
      const double w = (Vec2(s.vx[k], s.vy[k]) - wall.velocity).dot(n);  // < 0: approaching
      if (!(w < 0.0)) continue;
      s.vx[k] -= w * n.x();
      s.vy[k] -= w * n.y();
      s.e[k] += 0.5 * w * w;
      ++impulses;
    }
  }
  return impulses;
}

std::size_t enforce_contact_gap(ParticleStore& s, const NeighbourList& list, const ContactGap& g) {
  if (!(g.fraction > 0.0)) return 0;
  const std::size_t no = s.n_owned;
  // Each body's bounding box (exact min/max: any thread split gives the same boxes). A pair
  // is a candidate only closer than fraction × the touching distance ≤ fraction × Δ, so a row
  // farther than that from every other body's box has none and its list is not read.
  int nb = 0;
#pragma omp parallel for reduction(max : nb) schedule(static)
  for (std::size_t i = 0; i < no; ++i) nb = std::max(nb, s.body[i] + 1);
  constexpr double inf = std::numeric_limits<double>::infinity();
  std::vector<double> box(4 * static_cast<std::size_t>(nb));  // x0, x1, y0, y1 per body
  for (int b = 0; b < nb; ++b) {
    box[4 * b] = box[4 * b + 2] = inf;
    box[4 * b + 1] = box[4 * b + 3] = -inf;
  }
#pragma omp parallel
  {
    std::vector<double> mine(box);
#pragma omp for schedule(static) nowait
    for (std::size_t i = 0; i < no; ++i) {
      double* m = &mine[4 * static_cast<std::size_t>(s.body[i])];
      m[0] = std::min(m[0], s.x[i]);
      m[1] = std::max(m[1], s.x[i]);
      m[2] = std::min(m[2], s.y[i]);
      m[3] = std::max(m[3], s.y[i]);
    }
#pragma omp critical
    for (std::size_t k = 0; k < box.size(); k += 4) {
      box[k] = std::min(box[k], mine[k]);
      box[k + 1] = std::max(box[k + 1], mine[k + 1]);
      box[k + 2] = std::min(box[k + 2], mine[k + 2]);
      box[k + 3] = std::max(box[k + 3], mine[k + 3]);
    }
  }
  const double reach = g.fraction * g.spacing * (1.0 + 1e-9);
  auto near_other_body = [&](std::size_t i) {
    for (int b = 0; b < nb; ++b) {
      if (b == s.body[i]) continue;
      const double* m = &box[4 * static_cast<std::size_t>(b)];
      if (s.x[i] > m[0] - reach && s.x[i] < m[1] + reach && s.y[i] > m[2] - reach && s.y[i] < m[3] + reach)
        return true;
    }
    return false;
  };
  // Which rows have a candidate pair, found in parallel: the candidates depend on positions
  // and cell widths only, which the impulses leave alone, so the serial sweep below visits
  // the same pairs in the same order as a sweep over every row (a few rows at interfaces).
  std::vector<std::uint8_t> has(no, 0);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < no; ++i) {
    if (!near_other_body(i)) continue;
    for (int q = static_cast<int>(list.lower[i]); q < list.count[i]; ++q) {
      const auto j = static_cast<std::size_t>(list.neighbour(i, q));
      if (j < no && contact_gap_candidate(s, i, j, g)) {
        has[i] = 1;
        break;
      }
    }
  }
  std::size_t impulses = 0;
  for (std::size_t i = 0; i < no; ++i) {
    if (!has[i]) continue;
    for (int q = static_cast<int>(list.lower[i]); q < list.count[i]; ++q) {
      const auto j = static_cast<std::size_t>(list.neighbour(i, q));
      if (j >= no || !contact_gap_candidate(s, i, j, g)) continue;
      if (contact_gap_impulse(s, i, j, g)) ++impulses;
    }
  }
  return impulses;
}

}  // namespace shard
