#include "shard/particles/neighbour_list.hpp"

#include "shard/core/headroom.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <utility>

#include "shard/simd/pack.hpp"

namespace shard {

std::size_t NeighbourList::entries() const {
  std::size_t n = 0;
  for (std::int32_t c : count) n += static_cast<std::size_t>(c);
  return n;
}

std::size_t NeighbourList::bytes() const {
  return count.capacity() * sizeof(std::int32_t) + lower.capacity() * sizeof(double) +
         slots.capacity() * sizeof(std::int32_t) + offset.capacity() * sizeof(std::size_t) +
         index.capacity() * sizeof(std::int32_t);
}

namespace {

/// A uniform grid of cells no smaller than the cutoff, rows binned by a counting sort.
struct Grid {
  double x0 = 0, y0 = 0, cell = 1;
  std::int64_t nx = 1, ny = 1;
  std::int64_t cx(double x) const {
    return std::clamp<std::int64_t>(static_cast<std::int64_t>((x - x0) / cell), 0, nx - 1);
  }
  std::int64_t cy(double y) const {
    return std::clamp<std::int64_t>(static_cast<std::int64_t>((y - y0) / cell), 0, ny - 1);
  }
};

Grid bin(const double* x, const double* y, std::size_t n, double cutoff, NeighbourWorkspace& w) {
  Grid g;
  double xmin = std::numeric_limits<double>::max(), ymin = xmin, xmax = -xmin, ymax = -xmin;
#pragma omp parallel for schedule(static) reduction(min : xmin, ymin) reduction(max : xmax, ymax)
  for (std::size_t k = 0; k < n; ++k) {
    xmin = std::min(xmin, x[k]);
    xmax = std::max(xmax, x[k]);
    ymin = std::min(ymin, y[k]);
    ymax = std::max(ymax, y[k]);
  }
  // Cells no smaller than the cutoff; coarsen if the box is sparse so the grid stays O(N).
  double cell = cutoff;
  auto cells = [&](double c) { return (std::floor((xmax - xmin) / c) + 1) * (std::floor((ymax - ymin) / c) + 1); };
  while (cells(cell) > 4.0 * static_cast<double>(n) + 64.0) cell *= 1.5;
  g.x0 = xmin;
  g.y0 = ymin;
  g.cell = cell;
  g.nx = static_cast<std::int64_t>(std::floor((xmax - xmin) / cell)) + 1;
  g.ny = static_cast<std::int64_t>(std::floor((ymax - ymin) / cell)) + 1;
  const auto ncell = static_cast<std::size_t>(g.nx * g.ny);
  resize_with_headroom(w.cell_of, n);
  assign_with_headroom(w.start, ncell + 1, 0);
#pragma omp parallel for schedule(static)
  for (std::size_t k = 0; k < n; ++k) w.cell_of[k] = static_cast<std::int32_t>(g.cx(x[k]) * g.ny + g.cy(y[k]));
  for (std::size_t k = 0; k < n; ++k) ++w.start[static_cast<std::size_t>(w.cell_of[k]) + 1];
  for (std::size_t c = 0; c < ncell; ++c) w.start[c + 1] += w.start[c];
  resize_with_headroom(w.members, n);
  w.fill.assign(w.start.begin(), w.start.end() - 1);
  for (std::size_t k = 0; k < n; ++k)
    w.members[static_cast<std::size_t>(w.fill[static_cast<std::size_t>(w.cell_of[k])]++)] =
        static_cast<std::int32_t>(k);
  resize_with_headroom(w.mx, n);
  resize_with_headroom(w.my, n);
#pragma omp parallel for schedule(static)
  for (std::size_t q = 0; q < n; ++q) {
    const auto k = static_cast<std::size_t>(w.members[q]);
    w.mx[q] = x[k];
    w.my[q] = y[k];
  }
  return g;
}

/// Call f(q, bits) for the binned rows within `cutoff` of row i (i itself included): bit l of
/// `bits` set for binned row q + l. The three cells of one grid column are consecutive in the
/// binned order, so each column is one contiguous run of positions, tested a SIMD pack at a
/// time (the same arithmetic as a scalar test: the same lists).
template <class F>
void scan_near(const Grid& g, const NeighbourWorkspace& w, const double* x, const double* y,
               std::size_t i, double rc2, F&& f) {
  using R = simd::Pack<simd::kWidth>;
  constexpr int W = simd::kWidth;
  const std::int64_t cx = g.cx(x[i]), cy = g.cy(y[i]);
  const double xi = x[i], yi = y[i];
  const R Xi(xi), Yi(yi), Rc2(rc2);
  const std::int64_t oy0 = std::max<std::int64_t>(cy - 1, 0), oy1 = std::min(cy + 1, g.ny - 1);
  for (std::int64_t ox = std::max<std::int64_t>(cx - 1, 0); ox <= std::min(cx + 1, g.nx - 1); ++ox) {
    std::int32_t q = w.start[static_cast<std::size_t>(ox * g.ny + oy0)];
    const std::int32_t end = w.start[static_cast<std::size_t>(ox * g.ny + oy1) + 1];
    for (; q + W <= end; q += W) {
      const R dx = R::load(&w.mx[static_cast<std::size_t>(q)]) - Xi;
      const R dy = R::load(&w.my[static_cast<std::size_t>(q)]) - Yi;
      if (const auto bits = static_cast<unsigned>((dx * dx + dy * dy < Rc2).bits())) f(q, bits);
    }
    for (; q < end; ++q) {
      const double dx = w.mx[static_cast<std::size_t>(q)] - xi, dy = w.my[static_cast<std::size_t>(q)] - yi;
      if (dx * dx + dy * dy < rc2) f(q, 1u);
    }
  }
}

/// Call f(row) for every row within `cutoff` of owned row i (not i itself), in cell order.
template <class F>
void for_each_near(const Grid& g, const NeighbourWorkspace& w, const double* x, const double* y,
                   std::size_t i, double rc2, F&& f) {
  scan_near(g, w, x, y, i, rc2, [&](std::int32_t q, unsigned bits) {
    for (; bits; bits &= bits - 1) {
      const auto j = static_cast<std::size_t>(w.members[static_cast<std::size_t>(q + std::countr_zero(bits))]);
      if (j != i) f(static_cast<std::int32_t>(j));
    }
  });
}

/// The number of rows within `cutoff` of owned row i, not i itself (which the scan counts once:
/// it is in its own column's run, at distance 0).
std::int32_t count_near(const Grid& g, const NeighbourWorkspace& w, const double* x, const double* y,
                        std::size_t i, double rc2) {
  std::int32_t c = 0;
  scan_near(g, w, x, y, i, rc2, [&](std::int32_t, unsigned bits) { c += std::popcount(bits); });
  return c - 1;
}

}  // namespace

void build_neighbour_list(const double* x, const double* y, const std::int64_t* key,
                          std::size_t n_owned, std::size_t n_rows, double cutoff,
                          std::int32_t sentinel, NeighbourList& out, NeighbourWorkspace& work) {
  constexpr int B = NeighbourList::kBlock;
  out.n_owned = n_owned;
  out.cutoff = cutoff;
  out.sentinel = sentinel;
  const std::size_t nb = (n_owned + B - 1) / B;
  out.count.assign(n_owned, 0);
  out.lower.assign(nb * B, 0.0);
  out.slots.assign(nb, 0);
  out.offset.assign(nb + 1, 0);
  if (n_owned == 0) {
    out.index.clear();
    return;
  }
  const Grid g = bin(x, y, n_rows, cutoff, work);
  const double rc2 = cutoff * cutoff;

  // Pass 1: counts, then each block's slot count and offset.
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n_owned; ++i) {
    out.count[i] = count_near(g, work, x, y, i, rc2);
  }
  for (std::size_t b = 0; b < nb; ++b) {
    std::int32_t m = 0;
    for (std::size_t i = b * B; i < std::min(n_owned, (b + 1) * B); ++i) m = std::max(m, out.count[i]);
    out.slots[b] = m;
    out.offset[b + 1] = out.offset[b] + static_cast<std::size_t>(m) * B;
  }
  // Every entry is written below (each lane its neighbours, then the sentinel to its block's
  // slot count; the lanes past n_owned here): no fill of the whole list first.
  resize_with_headroom(out.index, out.offset[nb]);
  for (std::size_t i = n_owned; i < nb * B; ++i)
    for (std::int32_t s = 0; s < out.slots[nb - 1]; ++s)
      out.index[out.offset[nb - 1] + static_cast<std::size_t>(s) * B + i % B] = sentinel;

  // Pass 2: each particle's neighbours sorted by key into its lane.
#pragma omp parallel
  {
    std::vector<std::pair<std::int64_t, std::int32_t>> near;
#pragma omp for schedule(static)
    for (std::size_t i = 0; i < n_owned; ++i) {
      near.clear();
      for_each_near(g, work, x, y, i, rc2, [&](std::int32_t j) { near.emplace_back(key[j], j); });
      std::sort(near.begin(), near.end());
      const std::size_t b = i / B, lane = i % B;
      std::size_t low = 0;
      for (std::size_t s = 0; s < near.size(); ++s) {
        out.index[out.offset[b] + s * B + lane] = near[s].second;
        if (near[s].first < key[i]) ++low;
      }
      for (auto s = near.size(); s < static_cast<std::size_t>(out.slots[b]); ++s)
        out.index[out.offset[b] + s * B + lane] = sentinel;
      out.lower[i] = static_cast<double>(low);
    }
  }
}

}  // namespace shard
