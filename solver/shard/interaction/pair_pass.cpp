// Pair sums of contact SPH (method.md §3): the pair pass over the neighbour lists, and the
// per-particle parts of the rates (the deviator's corrected gradient, the hoop terms of §4).
#include <cmath>

#include "shard/interaction/pair_gather.hpp"
#include "shard/interaction/rates.hpp"

namespace shard {

void Rates::resize(std::size_t n, bool axisymmetric) {
  // No zeroing: the pair pass writes every owned particle's sums, the hoop terms write theirs;
  // what neither writes (Lzz planar; hx, hy without a deviator) stays at the zero it was made.
  for (auto* v : {&drho, &ax, &ay, &power, &Lxx, &Lxy, &Lyx, &Lyy, &Lzz}) v->resize(n, 0.0);
  for (auto* v : {&hx, &hy, &de_hoop}) {
    if (axisymmetric)
      v->resize(n, 0.0);
    else
      v->clear();
  }
}

namespace {

// One block of W owned particles (lanes) against their neighbour slots; sums in slot order,
// i.e. each particle's neighbours in key order (neighbour_list.hpp), whatever W is.
// `gradient_L`: the deviator takes the corrected velocity gradient where the row has one
// (NumericsOptions::deviator_rate); written here, while the row is in cache, instead of the
// contact L. The trace seen by the density stays the contact one (drho).
template <class Recon, bool kArtificial, int W>
void pair_pass(const ParticleStore& s, const PairInputs& t, const NeighbourView& nl,
               const Kernel& kern, double inv_w_dx, bool gradient_L, Rates& out) {
  using G = PairInputs;
  using R = simd::Pack<W>;
  constexpr int B = NeighbourList::kBlock;
  const std::size_t no = t.n_owned;
  const R support2(kern.support() * kern.support());
  const pair_gather::Reads reads{Recon::needs_gradients, kArtificial, t.colour};
#pragma omp parallel for schedule(static)
  for (std::size_t blk = 0; blk < nl.blocks; ++blk) {
    for (int q = 0; q < B / W; ++q) {
      const std::size_t i0 = blk * B + static_cast<std::size_t>(q) * W;
      if (i0 >= no) break;
      const PairParticle<R> a = pair_gather::consecutive<W>(t, i0, reads);
      // a's plane-slot colour gradient (frictionless contacts with its own images, see below)
      R a_pcx(0.0), a_pcy(0.0);
      if (reads.colour) {
        double px[W], py[W];
        for (int l = 0; l < W; ++l) {
          px[l] = t.plane_colour[2 * (i0 + static_cast<std::size_t>(l))];
          py[l] = t.plane_colour[2 * (i0 + static_cast<std::size_t>(l)) + 1];
        }
        a_pcx = R::load(px);
        a_pcy = R::load(py);
      }
      PairRatesT<R> acc{R(0.0), R(0.0), R(0.0), R(0.0), R(0.0), R(0.0), R(0.0), R(0.0)};
      const std::size_t base = nl.offset[blk] + static_cast<std::size_t>(q) * W;
      const std::int32_t* list = &nl.index[base];
      const std::uint8_t* act = nl.active ? &nl.active[base] : nullptr;
      for (int slot = 0; slot < nl.slots[blk]; ++slot) {
        // The rows of this slot: the list's, or those the active entries name (neighbour_list.hpp)
        std::int32_t idx[W];
        for (int l = 0; l < W; ++l) {
          if (!act) {
            idx[l] = list[static_cast<std::size_t>(slot) * B + static_cast<std::size_t>(l)];
          } else {
            const std::uint8_t e = act[static_cast<std::size_t>(slot) * B + static_cast<std::size_t>(l)];
            idx[l] = e == ActiveNeighbours::kNone ? nl.sentinel : list[static_cast<std::size_t>(e) * B + static_cast<std::size_t>(l)];
          }
        }
        PairParticle<R> b = pair_gather::rows<W>(t, idx, reads);
        const R dx = b.bx + (b.px - a.px), dy = b.by + (b.py - a.py);  // pair_inputs.hpp
        const PairGeometry<R> geo = pair_geometry(dx, dy, kern);
        const auto use = geo.r2 < support2;  // skin entries and padding add nothing
        // A body against its own images across a free-slip plane: the interface normal comes
        // from both rows' plane-slot colour gradients (frictionless_contact.hpp); between
        // bodies from the body slot, already in the rows.
        PairParticle<R> ap = a;
        if (reads.colour) {
          const auto own_wall = a.body == b.body && colour_slots(a, b).plane;
          if (simd::any(own_wall)) {
            double px[W], py[W];
            for (int l = 0; l < W; ++l) {
              px[l] = t.plane_colour[2 * static_cast<std::size_t>(idx[l])];
              py[l] = t.plane_colour[2 * static_cast<std::size_t>(idx[l]) + 1];
            }
            b.g[PairInputs::colour_x] = simd::select(own_wall, R::load(px), b.g[PairInputs::colour_x]);
            b.g[PairInputs::colour_y] = simd::select(own_wall, R::load(py), b.g[PairInputs::colour_y]);
            ap.g[PairInputs::colour_x] = simd::select(own_wall, a_pcx, a.g[PairInputs::colour_x]);
            ap.g[PairInputs::colour_y] = simd::select(own_wall, a_pcy, a.g[PairInputs::colour_y]);
          }
          // Between bodies: each side's colour for the other's body where it has several.
          const auto cross = a.body != b.body && use;
          if (t.body_slots && simd::any(cross)) {
            std::int32_t ia[W];
            for (int l = 0; l < W; ++l) ia[l] = static_cast<std::int32_t>(i0) + l;
            pair_gather::take_body_colours<W>(t, ia, idx, cross, ap, b);
          }
        }
        add_pair_rates(acc, pair_rates<Recon, kArtificial>(ap, b, dx, dy, geo, kern, R(inv_w_dx)), use);
      }
      // The ρ factors of method.md §3: dρ = ρ Σ, a = Σ/ρ, power = Σ/ρ.
      for (int l = 0; l < W && i0 + static_cast<std::size_t>(l) < no; ++l) {
        const std::size_t k = i0 + static_cast<std::size_t>(l);
        const double rho = s.rho[k];
        out.drho[k] = rho * acc.drho.lane(l);
        out.ax[k] = acc.ax.lane(l) / rho;
        out.ay[k] = acc.ay.lane(l) / rho;
        out.power[k] = acc.power.lane(l) / rho;
        if (gradient_L && t.grad_valid[k]) {
          const double* g = t.rows[k].g;
          out.Lxx[k] = g[G::vxx];
          out.Lxy[k] = g[G::vxy];
          out.Lyx[k] = g[G::vyx];
          out.Lyy[k] = g[G::vyy];
        } else {
          out.Lxx[k] = acc.Lxx.lane(l);
          out.Lxy[k] = acc.Lxy.lane(l);
          out.Lyx[k] = acc.Lyx.lane(l);
          out.Lyy[k] = acc.Lyy.lane(l);
        }
      }
    }
  }
}

template <class Recon, bool kArtificial>
void pair_pass_width(const ParticleStore& s, const PairInputs& t, const NeighbourView& nl,
                     const Kernel& k, double inv_w_dx, bool gradient_L, PassWidth w, Rates& out) {
  if (w == PassWidth::scalar)
    pair_pass<Recon, kArtificial, 1>(s, t, nl, k, inv_w_dx, gradient_L, out);
  else
    pair_pass<Recon, kArtificial, simd::kWidth>(s, t, nl, k, inv_w_dx, gradient_L, out);
}

template <class Recon>
void pair_pass_art(const ParticleStore& s, const PairInputs& t, const NeighbourView& nl,
                   const Kernel& k, const InteractionOptions& o, PassWidth w, Rates& out) {
  const bool gradient_L = s.has_deviator && o.deviator_rate == DeviatorRate::gradient;
  if (o.artificial_stress > 0.0)
    pair_pass_width<Recon, true>(s, t, nl, k, 1.0 / k.value(o.spacing), gradient_L, w, out);
  else
    pair_pass_width<Recon, false>(s, t, nl, k, 0.0, gradient_L, w, out);
}

}  // namespace

void InteractionDriver::pair_pass(const ParticleStore& s, const PairInputs& t,
                                  const NeighbourView& nl, Rates& out) const {
  if (opt_.reconstruction == Reconstruction::first_order)
    pair_pass_art<FirstOrder>(s, t, nl, kernel_, opt_, width_, out);
  else if (opt_.limiter == Limiter::minmod)
    pair_pass_art<MusclMinmod>(s, t, nl, kernel_, opt_, width_, out);
  else
    pair_pass_art<MusclVanLeer>(s, t, nl, kernel_, opt_, width_, out);
}

void InteractionDriver::rates(const ParticleStore& s, const PairInputs& t, const NeighbourView& nl,
                              Rates& out) const {
  out.resize(s.n_owned, opt_.geometry == Geometry::axisymmetric);
  pair_pass(s, t, nl, out);  // with the deviator's L (deviator_rate) where it is the gradient
  if (opt_.geometry == Geometry::axisymmetric) source_terms(s, out);
}

void InteractionDriver::source_terms(const ParticleStore& s, Rates& out) const {
  // method.md §4. We use the exact 1/y rather than the regularised y/(y² + (0.1h)²): owned
  // particles are kept at y >= 0.1h by reflect_axis(), so 1/y <= 10/h is bounded, while the
  // regularised form would damp the first lattice row (y = Δ/2) by 6.8 % at h = 1.3Δ and
  // break homologous expansion next to the axis (tests/numerics/test_axisymmetric.cpp).
  // On packs of rows (their divisions are most of the cost), the rest one by one: the same
  // operations on every row.
  const bool deviator = s.has_deviator;
  auto rows = [&]<int W>(simd::Pack<W>, std::size_t k) {
    using R = simd::Pack<W>;
    const R inv_y = R(1.0) / R::load(&s.y[k]);
    const R rho = R::load(&s.rho[k]), vy = R::load(&s.vy[k]), P = R::load(&s.P[k]);
    (R::load(&out.drho[k]) + -rho * vy * inv_y).store(&out.drho[k]);
    (vy * inv_y).store(&out.Lzz[k]);
    if (deviator) {
      const R szz = R::load(&s.szz[k]);
      (R::load(&s.sxy[k]) * inv_y / rho).store(&out.hx[k]);
      ((R::load(&s.syy[k]) - szz) * inv_y / rho).store(&out.hy[k]);
      ((szz - P) * vy * inv_y / rho).store(&out.de_hoop[k]);
    } else {
      (-P * vy * inv_y / rho).store(&out.de_hoop[k]);
    }
  };
  constexpr int W = simd::kWidth;
  const std::size_t packs = s.n_owned / W;
#pragma omp parallel for schedule(static)
  for (std::size_t b = 0; b < packs; ++b) rows(simd::Pack<W>(0.0), b * W);
  for (std::size_t k = packs * W; k < s.n_owned; ++k) rows(simd::Pack<1>(0.0), k);
}

}  // namespace shard
