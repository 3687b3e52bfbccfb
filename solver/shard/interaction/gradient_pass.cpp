// Corrected gradients for the MUSCL reconstruction and the deviator rate (method.md §3
// "Higher order"): the gradient pass over the neighbour lists.
#include <algorithm>
#include <cmath>
#include <vector>

#include "shard/interaction/pair_gather.hpp"
#include "shard/interaction/rates.hpp"

namespace shard {

namespace {

// Per-particle finish: M⁻¹ times the raw sums (exact for linear fields), or zero gradients
// where M is near singular. A full interior neighbourhood gives M ≈ I (det ≈ 1); a corner
// about 1/4. Below 0.05 the particle has too few neighbours for a meaningful gradient.
// On packs, one particle per lane (the pass's block), or Pack<1> (the partner pass): det M =
// M00 M11 − M10 M01, M⁻¹ = adj(M)/det, and M⁻¹v = (column 1) v_y fused onto (column 0) v_x.
// `m` = the K = 4 + 2F sums, M row by row first; `g` = the kFieldGrads gradients.
template <int F, class R>
SHARD_INLINE auto finish(const R* m, R* g) {
  using G = PairInputs;
  using simd::fma, simd::select;
  const R det = m[0] * m[3] - m[2] * m[1];
  const auto valid = simd::abs(det) > R(0.05);
  const R inv_det = R(1.0) / select(valid, det, R(1.0));
  const R i00 = m[3] * inv_det, i10 = -m[2] * inv_det, i01 = -m[1] * inv_det, i11 = m[0] * inv_det;
  const R zero(0.0);
  for (int f = 0; f < 5; ++f) {
    const bool field = f < 2 || F == 5;
    const R a = field ? m[4 + 2 * f] : zero, b = field ? m[5 + 2 * f] : zero;
    g[2 * f] = select(valid, fma(i01, b, i00 * a), zero);
    g[2 * f + 1] = select(valid, fma(i11, b, i10 * a), zero);
  }
  static_assert(G::vxx == 0 && G::vyx == 2 && G::sxx_x == 4 && G::syy_x == 6 && G::sxy_x == 8 && G::kFieldGrads == 10);
  return valid;
}

// Colour = true: also the foreign colour gradients of every owned row (PairInputs::colour_x/y
// and plane_colour) and whether it has a sliding neighbour (PairInputs::foreign, the rows the
// partner pass revisits), in a masked branch that only slots with a sliding partner take.
template <int F, int W, bool Colour>
void gradient_pass(PairInputs& t, const NeighbourList& nl, const Kernel& kern, ActiveNeighbours& act) {
  using R = simd::Pack<W>;
  constexpr int B = NeighbourList::kBlock;
  constexpr int K = 4 + 2 * F;
  const std::size_t no = t.n_owned;
  const R support2(kern.support() * kern.support());
  const pair_gather::Reads reads{};  // the state only
#pragma omp parallel for schedule(static)
  for (std::size_t blk = 0; blk < nl.blocks(); ++blk) {
    int block_count[B] = {};  // active entries per lane of the block
    for (int q = 0; q < B / W; ++q) {
      const std::size_t i0 = blk * B + static_cast<std::size_t>(q) * W;
      if (i0 >= no) break;
      const PairParticle<R> a = pair_gather::consecutive<W>(t, i0, reads);
      R acc[K];
      for (R& v : acc) v = R(0.0);
      R cx(0.0), cy(0.0), px(0.0), py(0.0);  // foreign colour gradients: body and plane slots
      R foreign(0.0);                         // 1 where a sliding neighbour is within the support
      const std::size_t base = nl.offset[blk] + static_cast<std::size_t>(q) * W;
      const std::int32_t* idx = &nl.index[base];
      std::uint8_t* out = act.usable ? &act.slot[base] : nullptr;  // active entries, lane by lane
      int* count = &block_count[q * W];
      for (int s = 0; s < nl.slots[blk]; ++s, idx += B) {
        const PairParticle<R> b = pair_gather::rows<W>(t, idx, reads);
        const R dx = b.bx + (b.px - a.px), dy = b.by + (b.py - a.py);  // pair_inputs.hpp
        const R r2 = pair_distance2(dx, dy);
        const auto inside = r2 < support2;
        // Branch-free (which lanes are inside is unpredictable): every lane stores s at its next
        // free entry and advances only if inside; a store that does not advance is overwritten
        // by the lane's next entry or by kNone below. count[l] <= s, so it stays in the block.
        const int bits = inside.bits();
        for (int l = 0; l < W; ++l) {
          if (out) out[static_cast<std::size_t>(count[l]) * B + static_cast<std::size_t>(l)] = static_cast<std::uint8_t>(s);
          count[l] += (bits >> l) & 1;
        }
        const auto use = gradient_partner(a, b) && inside;
        const R r = simd::sqrt(r2);
        const R wr = kern.abs_derivative_over_r(r);
        add_gradient_terms<F>(a, b, dx, dy, wr, use, acc);
        if constexpr (Colour) {
          const ColourSlots<R> cs = colour_slots(a, b);
          const auto body = cs.body && inside, plane = cs.plane && inside;
          if (simd::any(body || plane)) {
            const R gx = b.vol * (wr * dx), gy = b.vol * (wr * dy);  // V_b ∇_a W
            cx = simd::select(body, cx + gx, cx);
            cy = simd::select(body, cy + gy, cy);
            px = simd::select(plane, px + gx, px);
            py = simd::select(plane, py + gy, py);
            foreign = simd::select(body || plane, R(1.0), foreign);
          }
        }
      }
      R grads[PairInputs::kFieldGrads];
      const int valid = finish<F>(acc, grads).bits();
      double out_g[PairInputs::kFieldGrads][W];
      for (int k = 0; k < PairInputs::kFieldGrads; ++k) grads[k].store(out_g[k]);
      for (int l = 0; l < W && i0 + static_cast<std::size_t>(l) < no; ++l) {
        const std::size_t i = i0 + static_cast<std::size_t>(l);
        double* g = t.rows[i].g;
        for (int k = 0; k < PairInputs::kFieldGrads; ++k) g[k] = out_g[k][l];
        t.grad_valid[i] = static_cast<unsigned char>((valid >> l) & 1);
        t.foreign[i] = Colour && foreign.lane(l) > 0.0;
        g[PairInputs::colour_x] = Colour ? cx.lane(l) : 0.0;
        g[PairInputs::colour_y] = Colour ? cy.lane(l) : 0.0;
        t.plane_colour[2 * i] = Colour ? px.lane(l) : 0.0;
        t.plane_colour[2 * i + 1] = Colour ? py.lane(l) : 0.0;
      }
    }
    // The block's active slot count; lanes with fewer entries hold kNone past theirs.
    const int most = *std::max_element(block_count, block_count + B);
    act.slots[blk] = most;
    if (!act.usable) continue;
    std::uint8_t* out = &act.slot[nl.offset[blk]];
    for (int l = 0; l < B; ++l)
      for (int s = block_count[l]; s < most; ++s)
        out[static_cast<std::size_t>(s) * B + static_cast<std::size_t>(l)] = ActiveNeighbours::kNone;
  }
}

template <int F, bool Colour>
void gradient_pass_width(PairInputs& t, const NeighbourList& nl, const Kernel& k, PassWidth w,
                         ActiveNeighbours& act) {
  if (w == PassWidth::scalar)
    gradient_pass<F, 1, Colour>(t, nl, k, act);
  else
    gradient_pass<F, simd::kWidth, Colour>(t, nl, k, act);
}

template <int F>
void gradient_pass_colour(PairInputs& t, const NeighbourList& nl, const Kernel& k, PassWidth w,
                          ActiveNeighbours& act) {
  if (t.colour)
    gradient_pass_width<F, true>(t, nl, k, w, act);
  else
    gradient_pass_width<F, false>(t, nl, k, w, act);
}

// The partner pass (InteractionDriver::partner_gradients): the owned rows with a sliding
// neighbour get their gradients again, now over their contact partners of one material as
// well — their own images across a free-slip plane, and other bodies of their material (and
// their images) — where the contact holds in compression (pair_kernel.hpp contact_holds), each
// partner's velocity less the slip (slip_free_velocity, from the first-pass gradients of both
// rows: this pass runs after the halo rows and images have theirs). Scalar, one row at a time
// in its list's key order, into a buffer copied back afterwards, so no row reads a gradient of
// this pass: the same bits for any width, thread count or split. A row with no partner keeps
// its first-pass gradients.
template <int F>
void partner_pass(PairInputs& t, const NeighbourList& nl, const Kernel& kern, const std::vector<int>& material) {
  using R = simd::Pack<1>;
  using G = PairInputs;
  constexpr int B = NeighbourList::kBlock;
  constexpr int K = 4 + 2 * F;
  std::vector<std::size_t> list;
  for (std::size_t i = 0; i < t.n_owned; ++i)
    if (t.foreign[i]) list.push_back(i);
  std::vector<double> grads(list.size() * G::kFieldGrads);
  std::vector<unsigned char> valid(list.size()), changed(list.size(), 0);
  const R support2(kern.support() * kern.support());
  const pair_gather::Reads reads{true, false, true};  // the state, the gradients, the colour
  auto material_of = [&](R body) {
    const double b = body.lane(0);
    return b >= 0.0 && b < static_cast<double>(material.size()) ? material[static_cast<std::size_t>(b)] : -1;
  };
#pragma omp parallel for schedule(static)
  for (std::size_t q = 0; q < list.size(); ++q) {
    const std::size_t i = list[q];
    const auto self = static_cast<std::int32_t>(i);
    const PairParticle<R> a = pair_gather::rows<1>(t, &self, reads);
    PairParticle<R> a_plane = a;  // a with its plane-slot colour gradient (own images)
    a_plane.g[G::colour_x] = R(t.plane_colour[2 * i]);
    a_plane.g[G::colour_y] = R(t.plane_colour[2 * i + 1]);
    const int mat = material_of(a.body);
    const std::size_t blk = i / B, lane = i % B;
    const std::int32_t* idx = &nl.index[nl.offset[blk] + lane];
    R acc[K];
    for (R& v : acc) v = R(0.0);
    bool any = false;
    for (int s = 0; s < nl.slots[blk]; ++s, idx += B) {
      PairParticle<R> b = pair_gather::rows<1>(t, idx, reads);
      const R dx = b.bx + (b.px - a.px), dy = b.by + (b.py - a.py);  // pair_inputs.hpp
      const R r2 = pair_distance2(dx, dy);
      if (!simd::any(r2 < support2)) continue;
      const R r = simd::sqrt(r2);
      if (!simd::any(gradient_partner(a, b))) {
        const ColourSlots<R> cs = colour_slots(a, b);
        const bool own_wall = simd::any(!cs.body && cs.plane);
        if (!own_wall && !(simd::any(cs.body) && mat >= 0 && material_of(b.body) == mat)) continue;
        const R nx = dx / r, ny = dy / r;
        if (!simd::any(contact_holds(a, b, nx, ny))) continue;
        PairParticle<R> a_body = a;  // the colour gradients of this pair of bodies
        if (!own_wall && t.body_slots)
          pair_gather::take_body_colours<1>(t, &self, idx, a.body != b.body, a_body, b);
        if (own_wall) {
          b.g[G::colour_x] = R(t.plane_colour[2 * static_cast<std::size_t>(*idx)]);
          b.g[G::colour_y] = R(t.plane_colour[2 * static_cast<std::size_t>(*idx) + 1]);
        }
        R vx, vy;
        slip_free_velocity(own_wall ? a_plane : a_body, b, dx, dy, nx, ny, vx, vy);
        b.vx = vx;
        b.vy = vy;
        any = true;
      }
      const R wr = kern.abs_derivative_over_r(r);
      add_gradient_terms<F>(a, b, dx, dy, wr, simd::Mask<1>(true), acc);
    }
    if (!any) continue;
    R g[G::kFieldGrads];
    valid[q] = static_cast<unsigned char>(finish<F>(acc, g).bits());
    for (int k = 0; k < G::kFieldGrads; ++k) grads[q * G::kFieldGrads + static_cast<std::size_t>(k)] = g[k].lane(0);
    changed[q] = 1;
  }
  for (std::size_t q = 0; q < list.size(); ++q) {
    if (!changed[q]) continue;
    const std::size_t i = list[q];
    for (int k = 0; k < G::kFieldGrads; ++k) t.rows[i].g[k] = grads[q * G::kFieldGrads + static_cast<std::size_t>(k)];
    t.grad_valid[i] = valid[q];
  }
}

// The per-body colour slots (PairInputs::body_colour) of the owned rows: where a row flagged
// by the gradient pass has more than one other body within its support, for each of them
// (the first kBodySlots in key order; a further one keeps the body-slot colour) the colour
// gradient of its contacts with that body (frictionless::interface_colour); empty slots
// elsewhere. Scalar, one row at a time in its list's key order: the same bits for any width,
// thread count or split.
void body_colours(PairInputs& t, const NeighbourList& nl, const Kernel& kern) {
  using R = simd::Pack<1>;
  constexpr int B = NeighbourList::kBlock, K = PairInputs::kBodySlots;
  constexpr auto S = static_cast<std::size_t>(PairInputs::kSlotDoubles);
  const double support2 = kern.support() * kern.support();
  const pair_gather::Reads reads{};
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < t.n_owned; ++i) {
    double* out = &t.body_colour[S * i];
    for (int q = 0; q < K; ++q) {
      out[3 * q] = -1.0;
      out[3 * q + 1] = out[3 * q + 2] = 0.0;
    }
    if (!t.foreign[i]) continue;
    const auto self = static_cast<std::int32_t>(i);
    const PairParticle<R> a = pair_gather::rows<1>(t, &self, reads);
    double body[K], cx[K] = {}, cy[K] = {};
    int n = 0;
    const std::size_t blk = i / B, lane = i % B;
    const std::int32_t* idx = &nl.index[nl.offset[blk] + lane];
    for (int s = 0; s < nl.slots[blk]; ++s, idx += B) {
      const PairParticle<R> b = pair_gather::rows<1>(t, idx, reads);
      const R dx = b.bx + (b.px - a.px), dy = b.by + (b.py - a.py);  // pair_inputs.hpp
      const R r2 = pair_distance2(dx, dy);
      const double bb = b.body.lane(0);
      if (!(r2.lane(0) < support2) || bb == a.body.lane(0)) continue;
      int k = 0;
      while (k < n && body[k] != bb) ++k;
      if (k == n) {
        if (n == K) continue;
        body[n++] = bb;
      }
      const R r = simd::sqrt(r2);
      const R wr = kern.abs_derivative_over_r(r);
      cx[k] += (b.vol * (wr * dx)).lane(0);  // V_b ∇_a W, as the body slot sums it
      cy[k] += (b.vol * (wr * dy)).lane(0);
    }
    if (n < 2) continue;
    for (int k = 0; k < n; ++k) {
      out[3 * k] = body[k];
      frictionless::interface_colour(cx, cy, n, k, out[3 * k + 1], out[3 * k + 2]);
    }
  }
}

}  // namespace

bool InteractionDriver::needs_gradients(bool has_deviator) const {
  return opt_.reconstruction == Reconstruction::muscl ||
         (has_deviator && opt_.deviator_rate == DeviatorRate::gradient);
}

bool InteractionDriver::has_partner_pass() const { return !opt_.body_material.empty(); }

bool InteractionDriver::partner_gradients(PairInputs& t, const NeighbourList& nl) const {
  if (!has_partner_pass()) return false;
  if (t.colour) {
    if (needs_stress_gradients())
      partner_pass<5>(t, nl, kernel_, opt_.body_material);
    else
      partner_pass<2>(t, nl, kernel_, opt_.body_material);
  }
  return true;
}

void InteractionDriver::gradients(PairInputs& t, const NeighbourList& nl, ActiveNeighbours& act) const {
  t.colour = t.sliding_rows;
  if (needs_stress_gradients())
    gradient_pass_colour<5>(t, nl, kernel_, width_, act);
  else
    gradient_pass_colour<2>(t, nl, kernel_, width_, act);
  if (t.colour && t.body_slots) body_colours(t, nl, kernel_);
}

}  // namespace shard
