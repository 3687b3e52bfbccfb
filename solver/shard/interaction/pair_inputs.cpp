#include "shard/interaction/pair_inputs.hpp"

#include "shard/core/headroom.hpp"

#include <cmath>
#include <numbers>

#include "shard/interaction/artificial_stress.hpp"
#include "shard/particles/neighbour_list.hpp"

namespace shard {

void PairInputs::resize(std::size_t no, std::size_t nl, std::size_t nr) {
  constexpr std::size_t B = NeighbourList::kBlock;
  n_owned = no;
  n_local = nl;
  n_rows = nr;
  const std::size_t n = (nr + B - 1) / B * B + B;  // padding, the last row the sentinel
  resize_with_headroom(rows, n);
  grad_valid.resize(no);
  foreign.resize(no);
  resize_with_headroom(source, n);
  resize_with_headroom(transform, n);
  resize_with_headroom(plane_colour, 2 * n);
  if (body_slots) resize_with_headroom(body_colour, static_cast<std::size_t>(kSlotDoubles) * n);
  // Padding rows: benign finite values, far from every particle (outside every support).
  for (std::size_t k = nr; k < n; ++k) {
    PairRow& r = rows[k];
    r = PairRow{};
    r.px = r.py = 1e30;
    r.Z = r.Zs = 1.0;
    r.c3 = 1.0 / 3.0;
    r.body = -1.0;
    r.key = -1.0;
    source[k] = static_cast<std::int32_t>(k);
    transform[k] = 0;
    plane_colour[2 * k] = plane_colour[2 * k + 1] = 0.0;
    if (body_slots)
      for (int q = 0; q < kSlotDoubles; ++q) body_colour[static_cast<std::size_t>(kSlotDoubles) * k + static_cast<std::size_t>(q)] = q % 3 == 0 ? -1.0 : 0.0;
  }
}

std::size_t PairInputs::bytes() const {
  return rows.capacity() * sizeof(PairRow) + grad_valid.capacity() + foreign.capacity() + (plane_colour.capacity() + body_colour.capacity()) * sizeof(double) +
         (source.capacity() + transform.capacity()) * sizeof(std::int32_t);
}

void pack_local_rows(const ParticleStore& s, Geometry g, std::int64_t key_stride, PairInputs& t) {
  const std::size_t n = t.n_local;
  const bool rz = g == Geometry::axisymmetric;
  const double inv2pi = 0.5 / std::numbers::pi;
  t.key_stride = key_stride;
  t.colour = false;  // until a gradient pass sets the colour gradients
#pragma omp parallel for schedule(static)
  for (std::size_t k = 0; k < n; ++k) {
    PairRow& r = t.rows[k];
    r.px = s.x[k];
    r.py = s.y[k];
    r.bx = 0.0;
    r.by = 0.0;
    r.vx = s.vx[k];
    r.vy = s.vy[k];
    const double P = s.P[k];
    if (s.has_deviator) {
      r.sxx = -P + s.sxx[k];
      r.syy = -P + s.syy[k];
      r.sxy = s.sxy[k];
    } else {
      r.sxx = -P;
      r.syy = -P;
      r.sxy = 0.0;
    }
    const double rho = s.rho[k];
    r.Z = rho * s.cL[k];
    r.Zs = rho * s.cS[k];
    r.c3 = s.cL[k] / 3.0;
    r.vol = rz ? s.mass[k] * inv2pi / (std::fabs(s.y[k]) * rho) : s.mass[k] / rho;
    r.body = static_cast<double>(s.body[k]);
    r.flags = row_flags(ContactRule::bonded, s.has_damage && s.D[k] >= 1.0);
    r.key = static_cast<double>(static_cast<std::int64_t>(s.id[k]) * key_stride);
    t.source[k] = static_cast<std::int32_t>(k);
    t.transform[k] = 0;
  }
}

bool has_sliding_rows(const PairInputs& t) {
  if (t.n_rows == 0) return false;
  const double body0 = t.rows[0].body;
  // From the end: the images and the last body's rows, where a scene that has them shows it.
  for (std::size_t k = t.n_rows; k-- > 0;) {
    if (t.rows[k].body != body0 || row_rule(t.rows[k].flags) == static_cast<double>(ContactRule::sliding)) return true;
  }
  return false;
}

void pack_artificial_stress(double epsilon, PairInputs& t) {
#pragma omp parallel for schedule(static)
  for (std::size_t k = 0; k < t.n_rows; ++k) {
    PairRow& r = t.rows[k];
    const ArtificialStress a = artificial_stress(PlaneStress{r.sxx, r.syy, r.sxy}, epsilon);
    r.art_xx = a.xx;
    r.art_yy = a.yy;
    r.art_xy = a.xy;
  }
}

}  // namespace shard
