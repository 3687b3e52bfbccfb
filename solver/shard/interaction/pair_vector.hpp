#pragma once
// The vector x_j − x_i of a pair (method.md §3), with ghosts taken from their source.
//
// A ghost is the image R x_s + b of an owned particle s across a plane. Its stored position is
// rounded, so for a plane off the origin (a strip wall at y = W) the pair (i, image of k) and its
// mirror partner (k, image of i) got vectors that differ by an ulp. The energy balance needs
// those two pairs to be exact mirrors: it is their powers that cancel, since no pair partner
// integrates a ghost. An ulp is enough to send the two pairs to different sides of a
// discontinuous branch (a failed pair released at σn* > 0 drops its shear traction too; MUSCL
// falls back to first order past a closing speed c/3), and the wall then did work: BC4 at
// 20 µm lost 1e-9 of its energy in one step, and the 10 µm runs 2e-8 to 8e-7.
// Computed as b + (R x_s − x_i), the vector has only one rounding for an axis-aligned plane
// (R has entries 0 and ±1), the sum x_i + x_k along the normal. That sum is symmetric, so
// the partners mirror exactly.
#include <cstdint>

#include "shard/core/types.hpp"

namespace shard {

/// What the pair loops need of a ghost: its transform from the source, and the source.
struct GhostFrame {
  Mat2 R;
  Vec2 b;
  std::int32_t source;
};

/// x_j − x_i for owned i at (xi, yi). Owned j: (xj, yj) − (xi, yi). Ghost j: the frame `g`
/// applied to its source's position (xs, ys).
[[gnu::always_inline]] inline Vec2 image_pair_vector(const GhostFrame& g, double xs, double ys,
                                                     double xi, double yi) {
  return g.b + (g.R * Vec2(xs, ys) - Vec2(xi, yi));
}

}  // namespace shard
