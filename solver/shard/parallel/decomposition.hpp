#pragma once
// Recursive coordinate bisection of the owned particles by count or by weight
// (architecture.md "Ranks"). A group of ranks [r0, r1) is split across the longer side of its
// particles' bounding box at the coordinate below which lies the share ⌊W (m − r0)/(r1 − r0)⌉
// of its total weight W (the particle count when there are no weights), m the middle rank;
// each half recurses. Weights are integers, so every sum is exact and the cut does not depend
// on the order in which ranks add them. The cut is found by bisection on the coordinate with a global
// count per trial (one vector reduction per trial for every group of a level), so no rank
// ever holds more than its own particles. Particles on a cut line go to the upper side, so
// a lattice column is never split and the balance is within one column of the target.
//
// The split only decides where particles live: the rates do not depend on it (sums run in
// key order, neighbour_list.hpp), so balance is its only concern.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "shard/parallel/communicator.hpp"

namespace shard::parallel {

class Decomposition {
 public:
  /// Bisect the particles at (x[k], y[k]), k < n, of every rank (collective), each of
  /// weight w[k] (> 0), or 1 if w is null.
  static Decomposition bisect(const Communicator& comm, const double* x, const double* y, std::size_t n,
                              const std::int64_t* w = nullptr);

  /// The rank whose part holds the point.
  int rank_of(double x, double y) const;
  int ranks() const { return ranks_; }

 private:
  struct Node {
    int r0 = 0, r1 = 1;  // ranks [r0, r1)
    int axis = 0;        // 0: x, 1: y
    double cut = 0;      // coordinate < cut: lower child
    int lower = -1, upper = -1;
  };
  std::vector<Node> nodes_;
  int ranks_ = 1;
};

}  // namespace shard::parallel
