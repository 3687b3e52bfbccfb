// The neighbour lists (particles/neighbour_list.hpp) against a brute-force search: every owned
// row lists exactly the rows closer than the cutoff (not itself), sorted by key, the count of
// smaller keys in `lower`, and the sentinel in every padding slot of its block — for a jittered
// lattice (many rows near the cell edges and near the cutoff) and for random points, with a
// number of owned rows that is not a multiple of the block.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

#include "shard/particles/neighbour_list.hpp"

namespace shard {
namespace {

struct Points {
  std::vector<double> x, y;
  std::vector<std::int64_t> key;
};

void expect_exact(const Points& p, std::size_t n_owned, double cutoff) {
  const std::size_t n = p.x.size();
  const auto sentinel = static_cast<std::int32_t>(n);
  NeighbourList nl;
  NeighbourWorkspace work;
  build_neighbour_list(p.x.data(), p.y.data(), p.key.data(), n_owned, n, cutoff, sentinel, nl, work);
  constexpr int B = NeighbourList::kBlock;
  ASSERT_EQ(nl.blocks(), (n_owned + B - 1) / B);
  std::size_t listed = 0;
  for (std::size_t i = 0; i < n_owned; ++i) {
    std::vector<std::pair<std::int64_t, std::int32_t>> want;
    for (std::size_t j = 0; j < n; ++j) {
      const double dx = p.x[j] - p.x[i], dy = p.y[j] - p.y[i];
      if (j != i && dx * dx + dy * dy < cutoff * cutoff) want.emplace_back(p.key[j], static_cast<std::int32_t>(j));
    }
    std::sort(want.begin(), want.end());
    ASSERT_EQ(nl.count[i], static_cast<std::int32_t>(want.size())) << "row " << i;
    std::size_t low = 0;
    for (std::size_t s = 0; s < want.size(); ++s) {
      ASSERT_EQ(nl.neighbour(i, static_cast<int>(s)), want[s].second) << "row " << i << " slot " << s;
      low += want[s].first < p.key[i];
    }
    EXPECT_EQ(nl.lower[i], static_cast<double>(low)) << "row " << i;
    for (int s = nl.count[i]; s < nl.slots[i / B]; ++s) ASSERT_EQ(nl.neighbour(i, s), sentinel) << "row " << i;
    listed += want.size();
  }
  EXPECT_EQ(nl.entries(), listed);
  // The lanes of the last block past n_owned hold only the sentinel.
  const std::size_t last = nl.blocks() - 1;
  for (std::size_t i = n_owned; i < nl.blocks() * B; ++i)
    for (int s = 0; s < nl.slots[last]; ++s)
      ASSERT_EQ(nl.index[nl.offset[last] + static_cast<std::size_t>(s) * B + i % B], sentinel);
}

TEST(NeighbourList, JitteredLatticeMatchesBruteForce) {
  // Δ = 1, cutoff 3.45 (2.3 h at h = 1.5 Δ): rows sit at all offsets from the cell edges, and
  // the jitter puts pairs on both sides of the cutoff.
  std::mt19937 gen(7);
  std::uniform_real_distribution<double> jitter(-0.2, 0.2);
  Points p;
  for (int ix = 0; ix < 23; ++ix)
    for (int iy = 0; iy < 17; ++iy) {
      p.x.push_back(ix + jitter(gen));
      p.y.push_back(iy + jitter(gen));
      p.key.push_back(static_cast<std::int64_t>(p.key.size()) * 7 % 1000003);  // keys out of row order
    }
  expect_exact(p, p.x.size() - 5, 3.45);  // the last rows are not owned (like images)
}

TEST(NeighbourList, RandomPointsMatchBruteForce) {
  std::mt19937 gen(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Points p;
  for (int k = 0; k < 700; ++k) {
    p.x.push_back(30.0 * u(gen));
    p.y.push_back(5.0 * u(gen));
    p.key.push_back(k);
  }
  expect_exact(p, 693, 1.3);
}

}  // namespace
}  // namespace shard
