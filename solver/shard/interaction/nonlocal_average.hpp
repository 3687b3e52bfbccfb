#pragma once
// The nonlocal average of the JH-2 damage driver (docs/method.md §7, "Nonlocal damage").
//
// For an owned particle i of a body whose material has a damage length ℓ:
//
//   q̄_i = Σ_j w(|x_i − x_j| / ℓ) V_j q_j / Σ_j w(|x_i − x_j| / ℓ) V_j,
//   w(ρ) = (1 − ρ²)² for ρ < 1, else 0,
//
// over the particles j of the same body (i included) within ℓ, with V_j = m_j/ρ_j and q_j
// the local damage driver of the last committed step (the store's damage_driver). The weight
// is the bell-shaped function of Bažant & Jirásek (J. Eng. Mech. 128 (2002) 1119–1149) with
// interaction radius ℓ: a function of distance over ℓ, not over the spacing, so a refined
// body averages over the same material neighbourhood. It is normalised by what the body
// holds within ℓ, so near a free surface or another body the average is one-sided (the usual
// choice; no images across walls, contacts or the axis). Axisymmetric: V_j is the ring
// volume and the distance is taken in the meridian plane. On the axis this is the exact
// volume average (every point of the ring at y_j is at that distance from an axis point);
// away from it, it neglects the ring's curvature over ℓ [choice].
//
// The sum over j runs in a fixed order — 3 × 3 cells of a grid fixed in space, each cell's
// particles by id — so q̄ does not depend on the thread count or on how the domain is split.
// The grid is built at the neighbour-list rebuilds with cells of ℓ_max + skin, which still
// holds every pair within ℓ while no particle has moved by more than half the skin
// (simulation/neighbour_schedule.hpp). Cells in whose 3 × 3 block no particle has a driver
// are skipped: in intact or fully failed material the average costs one flag test.
#include <cstdint>
#include <vector>

#include "shard/particles/particle_store.hpp"

namespace shard {

class NonlocalAverage {
 public:
  /// `lengths[b]`: the damage length of body b, m (0: the body's damage is local).
  explicit NonlocalAverage(std::vector<double> lengths = {});

  /// Whether any body has a damage length.
  bool active() const { return reach_ > 0.0; }
  /// The largest damage length, m (the halo a decomposed run needs, besides the skin).
  double reach() const { return reach_; }

  /// Bin the rows (owned and halo) of the bodies with a damage length on a grid of cell size
  /// reach() + skin.
  void rebuild(const ParticleStore& s, double skin);

  /// q̄ for the owned rows, from the store's positions, volumes and damage drivers at the
  /// state of the last rebuild's lists (rebuild() first). Rows of local bodies, and fully
  /// failed rows (D = 1, nothing left to grow), get 0.
  void average(const ParticleStore& s, std::vector<double>& q_bar);

  /// The weight w(r/ℓ) above.
  static double weight(double r2, double l2) {
    const double u = 1.0 - r2 / l2;
    return u > 0.0 ? u * u : 0.0;
  }

 private:
  std::vector<double> length_;       // by body
  double reach_ = 0;
  double cell_ = 0;                  // cell size, m
  std::vector<std::int64_t> key_;    // distinct cell keys, ascending
  std::vector<std::int32_t> start_;  // key_[c]'s rows are rows_[start_[c] .. start_[c + 1])
  std::vector<std::uint32_t> rows_;  // store rows, by cell, then by id
  std::vector<std::int32_t> around_; // 9 cell indices per cell (−1: empty), row-major dy, dx
  std::vector<std::int32_t> cell_of_;  // cell index per owned row (−1: not binned)
  std::vector<char> has_;            // per cell: a driver in it (per average())
  std::vector<char> driven_;         // per cell: a driver in its 3 × 3 block (per average())
};

}  // namespace shard
