#pragma once
// Loading pair-kernel particles (pair_kernel.hpp) from the pair inputs: W rows — the lanes of
// a block of owned particles, or the neighbours in one slot — read block by block (eight
// doubles of each row, transposed in registers; simd::load_transposed) rather than gathered
// field by field: a row's fields share cache lines, and a transpose of eight loads is much
// cheaper than eight gathers.
#include <cstdint>

#include "shard/interaction/pair_inputs.hpp"
#include "shard/interaction/pair_kernel.hpp"
#include "shard/simd/pack.hpp"

namespace shard::pair_gather {

/// What a pass reads of a row besides the state (blocks 0 and 1).
struct Reads {
  bool gradients = false;   // block 2 and the first two of block 3
  bool artificial = false;  // the Gray–Monaghan stress in block 3
  bool colour = false;      // the foreign colour gradient in block 3 (sliding contacts)
};

/// The W rows `idx[0 .. W)` of the pair inputs as a pair-kernel particle with W lanes.
/// What is not read stays zero for the colour gradient (the contact then uses the pair
/// direction) and unset otherwise.
template <int W>
SHARD_INLINE PairParticle<simd::Pack<W>> rows(const PairInputs& t, const std::int32_t* idx, Reads r) {
  using R = simd::Pack<W>;
  using G = PairInputs;
  constexpr int D = PairInputs::kRowDoubles;
  const double* base = t.data();
  const double* row[W];
  for (int l = 0; l < W; ++l) row[l] = base + static_cast<std::size_t>(idx[l]) * D;
  PairParticle<R> p;
  R b[8];
  simd::load_transposed(row, b);  // block 0
  p.px = b[0], p.py = b[1], p.bx = b[2], p.by = b[3], p.vx = b[4], p.vy = b[5], p.sxx = b[6], p.syy = b[7];
  for (int l = 0; l < W; ++l) row[l] += 8;
  simd::load_transposed(row, b);  // block 1
  p.sxy = b[0], p.Z = b[1], p.Zs = b[2], p.c3 = b[3], p.vol = b[4], p.body = b[5], p.flags = b[6];
  if (r.gradients) {
    for (int l = 0; l < W; ++l) row[l] += 8;
    simd::load_transposed(row, b);  // block 2: g[0..8)
    for (int k = 0; k < 8; ++k) p.g[k] = b[k];
  }
  if (r.gradients || r.artificial || r.colour) {
    for (int l = 0; l < W; ++l) row[l] = base + static_cast<std::size_t>(idx[l]) * D + 24;
    simd::load_transposed(row, b);  // block 3: g[8..12), art_xx, art_yy, art_xy
    p.g[8] = b[0], p.g[9] = b[1], p.g[G::colour_x] = b[2], p.g[G::colour_y] = b[3];
    p.axx = b[4], p.ayy = b[5], p.axy = b[6];
  } else {
    p.g[G::colour_x] = p.g[G::colour_y] = R(0.0);
  }
  return p;
}

/// Contacts between bodies where a row has per-body colour slots (PairInputs::body_colour):
/// each side of the lanes in `cross` takes, in place of its body-slot colour gradient, its
/// slot for the other side's body if it has one (frictionless::interface_colour). `ia`, `ib`:
/// the rows of the two sides, lane by lane.
template <int W>
SHARD_INLINE void take_body_colours(const PairInputs& t, const std::int32_t* ia, const std::int32_t* ib,
                                    decltype(simd::Pack<W>(0.0) == simd::Pack<W>(0.0)) cross,
                                    PairParticle<simd::Pack<W>>& a, PairParticle<simd::Pack<W>>& b) {
  using R = simd::Pack<W>;
  using G = PairInputs;
  constexpr auto S = static_cast<std::size_t>(PairInputs::kSlotDoubles);
  double c[4][W];  // a x, a y, b x, b y
  for (int l = 0; l < W; ++l) {
    c[0][l] = a.g[G::colour_x].lane(l);
    c[1][l] = a.g[G::colour_y].lane(l);
    c[2][l] = b.g[G::colour_x].lane(l);
    c[3][l] = b.g[G::colour_y].lane(l);
  }
  for (int bits = cross.bits(), l = 0; bits; bits >>= 1, ++l) {
    if (!(bits & 1)) continue;
    const double body_a = a.body.lane(l), body_b = b.body.lane(l);
    const double* sa = &t.body_colour[S * static_cast<std::size_t>(ia[l])];
    const double* sb = &t.body_colour[S * static_cast<std::size_t>(ib[l])];
    for (int q = 0; q < PairInputs::kBodySlots; ++q) {
      if (sa[3 * q] == body_b) c[0][l] = sa[3 * q + 1], c[1][l] = sa[3 * q + 2];
      if (sb[3 * q] == body_a) c[2][l] = sb[3 * q + 1], c[3][l] = sb[3 * q + 2];
    }
  }
  a.g[G::colour_x] = R::load(c[0]);
  a.g[G::colour_y] = R::load(c[1]);
  b.g[G::colour_x] = R::load(c[2]);
  b.g[G::colour_y] = R::load(c[3]);
}

/// W consecutive rows from `first` (a block's owned particles).
template <int W>
SHARD_INLINE PairParticle<simd::Pack<W>> consecutive(const PairInputs& t, std::size_t first, Reads r) {
  std::int32_t idx[W];
  for (int l = 0; l < W; ++l) idx[l] = static_cast<std::int32_t>(first) + l;
  return rows<W>(t, idx, r);
}

}  // namespace shard::pair_gather
