// Recursive coordinate bisection (decomposition.hpp).
#include "shard/parallel/decomposition.hpp"

#include <cmath>
#include <cstdint>
#include <limits>

namespace shard::parallel {

Decomposition Decomposition::bisect(const Communicator& comm, const double* x, const double* y,
                                    std::size_t n, const std::int64_t* w) {
  Decomposition d;
  d.ranks_ = comm.size();
  d.nodes_.push_back(Node{0, comm.size(), 0, 0, -1, -1});
  std::vector<int> node_of(n, 0);  // the leaf each particle is in so far
  std::vector<int> level{0};       // nodes to split at this level
  constexpr double kInf = std::numeric_limits<double>::infinity();
  while (!level.empty()) {
    std::vector<int> active;
    for (int k : level)
      if (d.nodes_[static_cast<std::size_t>(k)].r1 - d.nodes_[static_cast<std::size_t>(k)].r0 > 1) active.push_back(k);
    if (active.empty()) break;
    const std::size_t G = active.size();
    std::vector<int> slot(d.nodes_.size(), -1);
    for (std::size_t g = 0; g < G; ++g) slot[static_cast<std::size_t>(active[g])] = static_cast<int>(g);
    // Bounding boxes and total weights (counts) of the groups.
    std::vector<double> lo(2 * G, kInf), hi(2 * G, -kInf);
    std::vector<std::int64_t> count(G, 0);
    for (std::size_t k = 0; k < n; ++k) {
      const int g = slot[static_cast<std::size_t>(node_of[k])];
      if (g < 0) continue;
      const auto gi = static_cast<std::size_t>(g);
      lo[2 * gi] = std::fmin(lo[2 * gi], x[k]);
      lo[2 * gi + 1] = std::fmin(lo[2 * gi + 1], y[k]);
      hi[2 * gi] = std::fmax(hi[2 * gi], x[k]);
      hi[2 * gi + 1] = std::fmax(hi[2 * gi + 1], y[k]);
      count[gi] += w ? w[k] : 1;
    }
    comm.min_in_place(lo);
    comm.max_in_place(hi);
    comm.sum_in_place(count);
    std::vector<double> a(G), b(G);
    std::vector<std::int64_t> target(G);
    for (std::size_t g = 0; g < G; ++g) {
      Node& nd = d.nodes_[static_cast<std::size_t>(active[g])];
      const bool empty = count[g] == 0;
      nd.axis = !empty && (hi[2 * g + 1] - lo[2 * g + 1] > hi[2 * g] - lo[2 * g]) ? 1 : 0;
      a[g] = empty ? 0.0 : lo[2 * g + nd.axis];
      b[g] = empty ? 0.0 : hi[2 * g + nd.axis];
      const int mid = nd.r0 + (nd.r1 - nd.r0) / 2;
      target[g] = static_cast<std::int64_t>(std::llround(static_cast<double>(count[g]) * (mid - nd.r0) /
                                                          static_cast<double>(nd.r1 - nd.r0)));
    }
    // Bisection: the smallest cut c in [a, b] with weight(coordinate < c) >= target; b is
    // always such a cut once nudged past the largest coordinate.
    for (std::size_t g = 0; g < G; ++g) b[g] = std::nextafter(b[g], kInf);
    for (int it = 0; it < 60; ++it) {
      std::vector<double> c(G);
      for (std::size_t g = 0; g < G; ++g) c[g] = 0.5 * (a[g] + b[g]);
      std::vector<std::int64_t> below(G, 0);
      for (std::size_t k = 0; k < n; ++k) {
        const int g = slot[static_cast<std::size_t>(node_of[k])];
        if (g < 0) continue;
        const auto gi = static_cast<std::size_t>(g);
        const double v = d.nodes_[static_cast<std::size_t>(active[gi])].axis == 0 ? x[k] : y[k];
        if (v < c[gi]) below[gi] += w ? w[k] : 1;
      }
      comm.sum_in_place(below);
      bool moved = false;
      for (std::size_t g = 0; g < G; ++g) {
        if (!(c[g] > a[g] && c[g] < b[g])) continue;  // interval exhausted
        moved = true;
        (below[g] >= target[g] ? b[g] : a[g]) = c[g];
      }
      if (!moved) break;
    }
    std::vector<int> next;
    for (std::size_t g = 0; g < G; ++g) {
      const int k = active[g];
      Node lower, upper;
      {
        const Node& nd = d.nodes_[static_cast<std::size_t>(k)];
        const int mid = nd.r0 + (nd.r1 - nd.r0) / 2;
        lower = Node{nd.r0, mid, 0, 0, -1, -1};
        upper = Node{mid, nd.r1, 0, 0, -1, -1};
      }
      d.nodes_[static_cast<std::size_t>(k)].cut = b[g];
      d.nodes_[static_cast<std::size_t>(k)].lower = static_cast<int>(d.nodes_.size());
      d.nodes_.push_back(lower);
      d.nodes_[static_cast<std::size_t>(k)].upper = static_cast<int>(d.nodes_.size());
      d.nodes_.push_back(upper);
      next.push_back(d.nodes_[static_cast<std::size_t>(k)].lower);
      next.push_back(d.nodes_[static_cast<std::size_t>(k)].upper);
    }
    for (std::size_t k = 0; k < n; ++k) {
      const Node& nd = d.nodes_[static_cast<std::size_t>(node_of[k])];
      if (nd.lower < 0) continue;
      const double v = nd.axis == 0 ? x[k] : y[k];
      node_of[k] = v < nd.cut ? nd.lower : nd.upper;
    }
    level = next;
  }
  return d;
}

int Decomposition::rank_of(double x, double y) const {
  int k = 0;
  while (nodes_[static_cast<std::size_t>(k)].lower >= 0) {
    const Node& nd = nodes_[static_cast<std::size_t>(k)];
    k = (nd.axis == 0 ? x : y) < nd.cut ? nd.lower : nd.upper;
  }
  return nodes_[static_cast<std::size_t>(k)].r0;
}

}  // namespace shard::parallel
