#include "shard/interaction/nonlocal_average.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>

namespace shard {

namespace {
std::int64_t cell_key(std::int64_t ix, std::int64_t iy) {
  return ix * (std::int64_t{1} << 32) + (iy + (std::int64_t{1} << 31));
}
}  // namespace

NonlocalAverage::NonlocalAverage(std::vector<double> lengths) : length_(std::move(lengths)) {
  for (double l : length_) reach_ = std::max(reach_, l);
}

void NonlocalAverage::rebuild(const ParticleStore& s, double skin) {
  key_.clear();
  start_.clear();
  rows_.clear();
  around_.clear();
  cell_of_.assign(s.n_owned, -1);
  if (!active()) return;
  cell_ = reach_ + skin;
  struct Entry {
    std::int64_t key;
    std::int32_t id;
    std::uint32_t row;
  };
  std::vector<Entry> e;
  for (std::size_t r = 0; r < s.size(); ++r) {
    const std::size_t b = static_cast<std::size_t>(s.body[r]);
    if (b >= length_.size() || !(length_[b] > 0.0)) continue;
    const auto ix = static_cast<std::int64_t>(std::floor(s.x[r] / cell_));
    const auto iy = static_cast<std::int64_t>(std::floor(s.y[r] / cell_));
    e.push_back({cell_key(ix, iy), s.id[r], static_cast<std::uint32_t>(r)});
  }
  std::sort(e.begin(), e.end(), [](const Entry& a, const Entry& b) {
    return std::tie(a.key, a.id) < std::tie(b.key, b.id);
  });
  rows_.reserve(e.size());
  for (std::size_t k = 0; k < e.size(); ++k) {
    if (k == 0 || e[k].key != e[k - 1].key) {
      key_.push_back(e[k].key);
      start_.push_back(static_cast<std::int32_t>(k));
    }
    rows_.push_back(e[k].row);
    if (e[k].row < s.n_owned) cell_of_[e[k].row] = static_cast<std::int32_t>(key_.size() - 1);
  }
  start_.push_back(static_cast<std::int32_t>(e.size()));
  // The 3 × 3 block of every occupied cell.
  around_.assign(9 * key_.size(), -1);
  for (std::size_t c = 0; c < key_.size(); ++c) {
    const std::size_t r = rows_[static_cast<std::size_t>(start_[c])];
    const auto ix = static_cast<std::int64_t>(std::floor(s.x[r] / cell_));
    const auto iy = static_cast<std::int64_t>(std::floor(s.y[r] / cell_));
    int slot = 0;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx, ++slot) {
        const std::int64_t k = cell_key(ix + dx, iy + dy);
        const auto it = std::lower_bound(key_.begin(), key_.end(), k);
        if (it != key_.end() && *it == k) around_[9 * c + static_cast<std::size_t>(slot)] = static_cast<std::int32_t>(it - key_.begin());
      }
  }
}

void NonlocalAverage::average(const ParticleStore& s, std::vector<double>& q_bar) {
  q_bar.assign(s.n_owned, 0.0);
  if (!active() || key_.empty()) return;
  const std::size_t nc = key_.size();
  // Cells holding a driver, then cells with one in their block.
  has_.assign(nc, 0);
#pragma omp parallel for schedule(static)
  for (std::size_t c = 0; c < nc; ++c)
    for (std::int32_t k = start_[c]; k < start_[c + 1]; ++k)
      if (s.damage_driver[rows_[static_cast<std::size_t>(k)]] != 0.0) {
        has_[c] = 1;
        break;
      }
  driven_.assign(nc, 0);
#pragma omp parallel for schedule(static)
  for (std::size_t c = 0; c < nc; ++c)
    for (int t = 0; t < 9; ++t) {
      const std::int32_t a = around_[9 * c + static_cast<std::size_t>(t)];
      if (a >= 0 && has_[static_cast<std::size_t>(a)]) {
        driven_[c] = 1;
        break;
      }
    }
#pragma omp parallel for schedule(dynamic, 64)
  for (std::size_t i = 0; i < s.n_owned; ++i) {
    const std::int32_t c = cell_of_[i];
    if (c < 0 || !driven_[static_cast<std::size_t>(c)] || s.D[i] >= 1.0) continue;
    const std::int32_t b = s.body[i];
    const double l = length_[static_cast<std::size_t>(b)];
    const double l2 = l * l, xi = s.x[i], yi = s.y[i];
    double num = 0.0, den = 0.0;
    for (int t = 0; t < 9; ++t) {
      const std::int32_t a = around_[9 * static_cast<std::size_t>(c) + static_cast<std::size_t>(t)];
      if (a < 0) continue;
      for (std::int32_t k = start_[static_cast<std::size_t>(a)]; k < start_[static_cast<std::size_t>(a) + 1]; ++k) {
        const std::size_t j = rows_[static_cast<std::size_t>(k)];
        if (s.body[j] != b) continue;
        const double dx = s.x[j] - xi, dy = s.y[j] - yi;
        const double w = weight(dx * dx + dy * dy, l2);
        if (w == 0.0) continue;
        const double wv = w * s.mass[j] / s.rho[j];
        num += wv * s.damage_driver[j];
        den += wv;
      }
    }
    q_bar[i] = den > 0.0 ? num / den : 0.0;
  }
}

}  // namespace shard
