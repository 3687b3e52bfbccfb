#pragma once
// The pair inputs of one stage: what the pair passes read of every row. Rows:
//   [0, n_owned)           owned particles (their rates are computed)
//   [n_owned, n_local)     halo copies: particles owned elsewhere (another rank), packed from
//                          the store's halo rows like owned ones; they need no local source
//   [n_local, n_rows)      images: wall, axis and symmetry-plane mirrors of local rows
//                          (boundaries/images.hpp), made from their source row
//   [n_rows, size())       padding, ending with the sentinel row: far away from everything,
//                          so a neighbour slot pointing at it contributes nothing.
//
// Positions are held as p + b: p = R x_source (exact for axis-aligned planes, whose R has
// entries 0 and ±1) and b the plane offset (0 for local rows). The pair vector is computed
// as b_j + (p_j − x_i) (interaction/pair_kernel.hpp), with one rounding along the plane
// normal, symmetric in the two particles, so a ghost pair and its mirror partner are exact
// mirrors and walls at rest do no work (README "Reliability", Energy).
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "shard/core/types.hpp"
#include "shard/interaction/contact_rule.hpp"
#include "shard/particles/particle_store.hpp"

namespace shard {

/// Row flags as a number the SIMD passes can compare: the contact rule of the row's plane
/// (images; local rows are bonded) plus 4 if the particle is fully failed (D >= 1).
inline double row_flags(ContactRule rule, bool failed) {
  return static_cast<double>(static_cast<int>(rule)) + (failed ? 4.0 : 0.0);
}
/// The two parts of row_flags(): whether the particle is fully failed, and the contact rule.
inline bool row_failed(double flags) { return flags >= 4.0; }
inline double row_rule(double flags) { return row_failed(flags) ? flags - 4.0 : flags; }

/// One row of the pair inputs: 32 doubles in four blocks of eight, so the SIMD passes load a
/// neighbour slot's rows block by block and transpose them in registers (pair_gather.hpp)
/// instead of gathering every field. Block 0 is what every pass reads, block 1 the rest of
/// the state, blocks 2–3 the MUSCL gradients, the foreign colour gradient of the frictionless
/// contacts and the artificial stress.
struct alignas(64) PairRow {
  // block 0
  double px, py;    // position p + b: p = R x_source (see above)
  double bx, by;    //   b = the plane offset (0 for local rows)
  double vx, vy;    // velocity
  double sxx, syy;  // in-plane Cauchy stress −P I + S ...
  // block 1
  double sxy;
  double Z, Zs, c3; // ρ c_L, ρ c_S, c_L/3 (the strong-shock test's speed, pair_kernel.hpp)
  double vol;       // V = m/ρ planar, A = m/(2π|y|ρ) axisymmetric (§2)
  double body;      // body index
  double flags;     // row_flags()
  double key;       // sort key, exact in a double (< 2^53)
  // blocks 2 and 3
  double g[12];     // corrected gradients and the foreign colour gradient, PairInputs::Grad order
  double art_xx, art_yy, art_xy;  // Gray–Monaghan A (only when ε > 0)
  double pad;
};
static_assert(sizeof(PairRow) == 32 * sizeof(double));

struct PairInputs {
  /// Kernel-corrected gradients of the reconstructed fields (method.md §3): ∂v_a/∂x_b and
  /// ∂σ_ab/∂x_c of the in-plane Cauchy stress (the first kFieldGrads); then the foreign colour
  /// gradient c = Σ_f V_f ∇W over the row's neighbours of other bodies (and their images), a
  /// raw sum, not corrected: the interface normals of the frictionless contacts between bodies
  /// (interaction/frictionless_contact.hpp). The same sum over the images across free-slip,
  /// tension-free planes is `plane_colour`.
  enum Grad { vxx, vxy, vyx, vyy, sxx_x, sxx_y, syy_x, syy_y, sxy_x, sxy_y, colour_x, colour_y, kGrads };
  static constexpr int kFieldGrads = colour_x;
  static constexpr int kRowDoubles = 32;

  std::size_t n_owned = 0, n_local = 0, n_rows = 0;
  std::int64_t key_stride = 1;  // key = global id · key_stride + image code
  /// The rows' colour gradients are set (a gradient pass ran on a scene with sliding
  /// contacts): the pair pass reads them. Otherwise sliding contacts use the pair direction.
  bool colour = false;
  /// Some row belongs to another body than row 0, or is an image across a free-slip plane:
  /// the gradient pass forms the colour gradients. Set at each neighbour rebuild
  /// (has_sliding_rows), as the rows' bodies and planes hold until the next.
  bool sliding_rows = false;

  std::vector<PairRow> rows;
  std::vector<unsigned char> grad_valid;  // owned rows: the correction matrix was invertible
  std::vector<unsigned char> foreign;     // owned rows: a sliding neighbour within the support
  /// Per row (x, y): the colour gradient over the images across free-slip, tension-free planes
  /// (see Grad), for the contacts of a body with its own images there. Owned rows from the
  /// gradient pass, images mapped from their source, halo rows from their owner — like g.
  std::vector<double> plane_colour;
  /// Per row, kBodySlots slots of (body, c_x, c_y): where a row has more than one other body
  /// within its support (where an interface meets another), the colour gradient it takes for
  /// its contacts with each of them (frictionless::interface_colour); body −1 marks an empty
  /// slot, and a row with at most one other body has none (its body-slot colour is then that
  /// body's). Owned rows from the gradient pass, images mapped, halo rows from their owner.
  /// Kept only where `body_slots` (InteractionOptions::body_slots); empty otherwise.
  static constexpr int kBodySlots = 3, kSlotDoubles = 3 * kBodySlots;
  bool body_slots = false;
  std::vector<double> body_colour;
  std::vector<std::int32_t> source;       // images: the local row they mirror; local: itself
  std::vector<std::int32_t> transform;    // images: transform index (images.hpp); local: 0

  std::size_t size() const { return rows.size(); }
  std::int32_t sentinel() const { return static_cast<std::int32_t>(size()) - 1; }
  double x(std::size_t k) const { return rows[k].px + rows[k].bx; }
  double y(std::size_t k) const { return rows[k].py + rows[k].by; }
  const double* data() const { return &rows[0].px; }

  /// Size for n_rows rows plus padding (owned SIMD blocks may read up to a multiple of the
  /// block width past n_owned) and the sentinel; sets the padding rows.
  void resize(std::size_t n_owned, std::size_t n_local, std::size_t n_rows);
  std::size_t bytes() const;
};

/// Fill the local rows [0, n_local) from the store's rows (owned and halo, store index =
/// row index): the halo fields of the registry (field_registry.hpp). Keys are id · stride.
void pack_local_rows(const ParticleStore& s, Geometry g, std::int64_t key_stride, PairInputs& t);

/// Whether any row [0, n_rows) is of another body than row 0 or an image across a free-slip
/// plane (a sliding contact is possible).
bool has_sliding_rows(const PairInputs& t);

/// Gray–Monaghan artificial stress of every row (rows [0, n_rows)), when ε > 0.
void pack_artificial_stress(double epsilon, PairInputs& t);

}  // namespace shard
