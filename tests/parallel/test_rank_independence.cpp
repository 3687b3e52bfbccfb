// Rank-count independence (architecture.md "Ranks"): a decomposed run must give the serial
// run's particles and fields bit for bit. Every per-particle sum runs over a key-sorted
// neighbour list (neighbour_list.hpp), the halo rows carry their owners' values exactly
// (parallel/halo.hpp), global sums are taken in id order on rank 0 (parallel/gather.hpp)
// and the contact constraint sweeps the serial order (parallel/contact_gap_ranks.hpp), so
// the expected difference is zero: the tolerance is exact equality of the bits.
//
// Run under `mpirun -np K` (tests/parallel/CMakeLists.txt registers K = 1 … 4): rank 0 also
// runs the serial reference, on its own, then compares the gathered decomposed state.
#include <gtest/gtest.h>
#include <mpi.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "glass_rods_scene.hpp"
#include "shard/parallel/decomposition.hpp"
#include "shard/parallel/gather.hpp"
#include "shard/particles/field_registry.hpp"
#include "shard/scene/case_parser.hpp"
#include "shard/scene/material_file.hpp"
#include "shard/simulation/simulation.hpp"

namespace shard {
namespace {

using parallel::Communicator;

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// Steps per scene: enough for the lists to be rebuilt and particles to change ranks several
// times (the fastest bodies move ~4 spacings), small enough for a few seconds on 2 cores.
constexpr int kSteps = 40;

struct Outcome {
  ParticleStore state;  // whole scene, id order (root only for the decomposed run)
  GlobalSums sums;
  std::vector<ProbeSample> probes;
  double time = 0, dt = 0;
  std::int64_t step = 0;
  std::size_t impulses = 0, builds = 0;
  parallel::DomainStats domain;
};

Outcome run(const Case& c, const Communicator& comm, parallel::Balance balance = parallel::Balance::count) {
  Simulation sim(c, comm);
  sim.set_balance(balance);
  for (int k = 0; k < kSteps; ++k) sim.advance();
  Outcome o;
  o.sums = sim.sums();
  for (const ProbeGauge& g : sim.probes()) o.probes.push_back(sim.sample(g));
  o.state = sim.distributed() ? parallel::gather_by_id(comm, sim.particles()) : sim.particles();
  o.time = sim.time();
  o.dt = sim.last_dt();
  o.step = sim.step();
  o.impulses = sim.contact_impulses();
  o.builds = sim.neighbour_builds();
  o.domain = sim.domain_stats();
  return o;
}

Case scene(const std::string& toml) {
  return parse_case_text(toml, "rank_test.toml", {}, load_material_library(SHARD_TEST_MATERIALS_DIR));
}

/// Run serially (rank 0) and on every rank; compare on rank 0. Returns the serial outcome.
Outcome expect_rank_independent(const Case& c, parallel::Balance balance = parallel::Balance::count) {
  const Communicator world = Communicator::world();
  Outcome serial;
  if (world.is_root()) serial = run(c, Communicator{});
  const Outcome par = run(c, world, balance);
  const std::vector<std::size_t> owned = world.all_gather(std::vector<std::size_t>{par.domain.owned});
  if (!world.is_root()) return serial;
  const ParticleStore& a = serial.state;
  const ParticleStore& b = par.state;
  EXPECT_EQ(par.step, serial.step);
  EXPECT_TRUE(same_bits(par.time, serial.time));
  EXPECT_TRUE(same_bits(par.dt, serial.dt));
  EXPECT_EQ(par.impulses, serial.impulses);
  EXPECT_EQ(par.builds, serial.builds);
  EXPECT_EQ(b.n_owned, a.n_owned);
  if (b.n_owned != a.n_owned) return serial;
  std::size_t wrong_ids = 0;
  for (std::size_t k = 0; k < a.n_owned; ++k) wrong_ids += b.id[k] != a.id[k];
  EXPECT_EQ(wrong_ids, 0u);
  if (wrong_ids) return serial;
  for (const StoreField& f : kStoreFields) {
    if (!a.carries(f.carrier)) continue;
    const std::vector<double>& va = a.*(f.member);
    const std::vector<double>& vb = b.*(f.member);
    std::size_t differ = 0, first = a.n_owned;
    for (std::size_t k = 0; k < a.n_owned; ++k)
      if (!same_bits(va[k], vb[k])) {
        if (differ++ == 0) first = k;
      }
    EXPECT_EQ(differ, 0u) << "field " << f.name << ": first at id " << a.id[first < a.n_owned ? first : 0]
                          << " serial " << (first < a.n_owned ? va[first] : 0.0) << " vs "
                          << (first < a.n_owned ? vb[first] : 0.0) << " on " << world.size() << " ranks";
  }
  const double sa[] = {serial.sums.mass, serial.sums.px, serial.sums.py, serial.sums.kinetic,
                       serial.sums.internal, serial.sums.total, serial.sums.max_D, serial.sums.failed_fraction};
  const double sb[] = {par.sums.mass, par.sums.px, par.sums.py, par.sums.kinetic,
                       par.sums.internal, par.sums.total, par.sums.max_D, par.sums.failed_fraction};
  for (std::size_t q = 0; q < std::size(sa); ++q) EXPECT_TRUE(same_bits(sa[q], sb[q])) << "global sum " << q;
  EXPECT_EQ(par.probes.size(), serial.probes.size());
  for (std::size_t p = 0; p < serial.probes.size() && p < par.probes.size(); ++p) {
    const ProbeSample &x = serial.probes[p], &y = par.probes[p];
    EXPECT_TRUE(same_bits(x.vx, y.vx) && same_bits(x.pressure, y.pressure) && same_bits(x.sxy, y.sxy) &&
                same_bits(x.D, y.D) && same_bits(x.x, y.x))
        << "probe " << p;
  }
  if (world.size() > 1) {
    // The split was real: this rank owned part of the scene and saw halo rows.
    EXPECT_GT(par.domain.rebalances, 0u);
    EXPECT_LT(par.domain.owned, a.n_owned);
    EXPECT_GT(par.domain.halo_rows, 0u);
    if (balance != parallel::Balance::count) return serial;
    // Balance by count (decomposition.hpp): each bisection level misses its target by at most
    // one lattice column (every scene here has at most 20 particles across), and a rank sits
    // below at most two levels (P <= 4), so the ranks differ by at most 4 columns.
    const auto [lo, hi] = std::minmax_element(owned.begin(), owned.end());
    EXPECT_LE(*hi - *lo, 4u * 20u) << "owned counts " << *lo << " … " << *hi;
  }
  return serial;
}

/// A B4C flyer at 2 km/s onto a B4C plate, free surfaces (damage grows), both of `material`.
std::string b4c_impact(const std::string& material) {
  return R"(
[scene]
geometry = "planar"
spacing  = "50 um"
end_time = "1 us"
[[body]]
name = "flyer"
material = ")" + material + R"("
x = ["-1 mm", "0 mm"]
y = ["0 mm", "1 mm"]
velocity = ["2000 m/s", "0 m/s"]
[[body]]
name = "target"
material = ")" + material + R"("
x = ["0 mm", "2 mm"]
y = ["0 mm", "1 mm"]
[[probe]]
name = "A"
at = ["0.5 mm", "0.5 mm"]
radius = "0.12 mm"
)";
}

// Planar JH-2: the B4C impact.
TEST(RankIndependence, PlanarJh2Impact) {
  const Outcome s = expect_rank_independent(scene(b4c_impact("b4c")));
  if (Communicator::world().is_root()) {
    EXPECT_GT(s.sums.max_D, 0.0) << "the scene must exercise JH-2 damage";
  }
}

// Nonlocal damage (interaction/nonlocal_average.hpp): the same B4C impact with a damage
// length of 4 spacings, wider than the pair passes' reach, so the halo must hold the
// averaging neighbourhood too; the average's fixed order makes it bitwise.
TEST(RankIndependence, PlanarJh2ImpactWithNonlocalDamage) {
  const Outcome s = expect_rank_independent(scene(b4c_impact("b4c-nonlocal") + R"(
[[material]]
name = "b4c-nonlocal"
base = "b4c"
damage_length = "0.2 mm"
)"));
  if (!Communicator::world().is_root()) return;
  EXPECT_GT(s.sums.max_D, 0.0) << "the scene must exercise JH-2 damage";
  double driven = 0;
  for (std::size_t k = 0; k < s.state.n_owned; ++k) driven = std::max(driven, s.state.damage_driver[k]);
  EXPECT_GT(driven, 0.0) << "and the nonlocal driver";
}

// Axisymmetric: two glass rods at 500 m/s (the paper's scene, coarse), with the axis images.
TEST(RankIndependence, AxisymmetricGlassRods) {
  const Outcome s = expect_rank_independent(scene(test::glass_rods_text() + R"(
[[probe]]
name = "axis"
at = ["1 mm", "0 mm"]
body = "target"
)"));
  if (Communicator::world().is_root()) {
    EXPECT_GT(s.sums.max_D, 0.0);
  }
}

// Balanced by cost (parallel/particle_cost.hpp) instead of count: the parts change, the
// particles and fields must not. A thin glass rod into a thicker one: unequal cross-sections
// and free surfaces, so the costs per column differ along the axis.
TEST(RankIndependence, AxisymmetricRodOnThickTargetBalancedByCost) {
  const Case c = scene(test::glass_rods_text(-10, -2, 1));
  expect_rank_independent(c, parallel::Balance::cost);
  // The parts did change: some rank owns a different number of particles than by count.
  const Communicator world = Communicator::world();
  if (world.size() == 1) return;
  const auto owned = [&](parallel::Balance b) {
    return world.all_gather(std::vector<std::size_t>{run(c, world, b).domain.owned});
  };
  const std::vector<std::size_t> by_count = owned(parallel::Balance::count), by_cost = owned(parallel::Balance::cost);
  if (world.is_root()) {
    EXPECT_NE(by_count, by_cost) << "the costs did not move a cut";
  }
}

// The weighted bisection against its exact answer: a 40 × 10 lattice of unit spacing
// (x = i + 1/2, y = j + 1/2) whose first 10 columns weigh 3 and the others 1 (W = 600),
// spread over the ranks in two different ways. On 2 ranks the cut must fall after column 9
// (weight 300 on each side, where the count puts it after column 19); on any count, each
// level misses its target by less than one column's weight, and the parts must not depend
// on which rank held which point.
TEST(Decomposition, WeightsMoveTheCutToTheirBalance) {
  const Communicator world = Communicator::world();
  const int K = world.size(), r = world.rank();
  auto points = [&](bool strided, std::vector<double>& x, std::vector<double>& y, std::vector<std::int64_t>& w) {
    for (int q = 0; q < 400; ++q) {
      const bool mine = strided ? q % K == r : q * K / 400 == r;
      if (!mine) continue;
      const int i = q / 10, j = q % 10;
      x.push_back(i + 0.5);
      y.push_back(j + 0.5);
      w.push_back(i < 10 ? 3 : 1);
    }
  };
  std::vector<double> x1, y1, x2, y2;
  std::vector<std::int64_t> w1, w2;
  points(true, x1, y1, w1);
  points(false, x2, y2, w2);
  const auto a = parallel::Decomposition::bisect(world, x1.data(), y1.data(), x1.size(), w1.data());
  const auto b = parallel::Decomposition::bisect(world, x2.data(), y2.data(), x2.size(), w2.data());
  const auto by_count = parallel::Decomposition::bisect(world, x1.data(), y1.data(), x1.size());
  std::vector<std::int64_t> weight(static_cast<std::size_t>(K), 0), count(static_cast<std::size_t>(K), 0);
  std::size_t disagree = 0, moved = 0;
  for (int q = 0; q < 400; ++q) {
    const int i = q / 10, j = q % 10;
    const int ra = a.rank_of(i + 0.5, j + 0.5);
    disagree += ra != b.rank_of(i + 0.5, j + 0.5);
    moved += ra != by_count.rank_of(i + 0.5, j + 0.5);
    weight[static_cast<std::size_t>(ra)] += i < 10 ? 3 : 1;
    ++count[static_cast<std::size_t>(ra)];
  }
  EXPECT_EQ(disagree, 0u) << "the parts depend on which rank held the points";
  if (K == 1) return;
  EXPECT_GT(moved, 0u) << "the weights did not change the split";
  if (K == 2) {
    EXPECT_EQ(weight[0], 300);
    EXPECT_EQ(count[0], 100);
  }
  // A rank sits below at most two levels (K <= 4); a column weighs at most 30.
  for (int k = 0; k < K; ++k) EXPECT_LE(std::abs(weight[static_cast<std::size_t>(k)] * K - 600), 2 * 30 * K) << "rank " << k;
}

// Rigid walls: an aluminium block at 1 km/s onto a no-slip wall, sliding on a free-slip
// wall that holds tension (corner images where the two meet).
TEST(RankIndependence, WallScene) {
  expect_rank_independent(scene(R"(
[scene]
geometry = "planar"
spacing  = "50 um"
end_time = "1 us"
[[body]]
name = "block"
material = "aluminium-6061-t6"
x = ["0 mm", "2 mm"]
y = ["0 mm", "1 mm"]
velocity = ["-1000 m/s", "0 m/s"]
[[wall]]
normal = [1, 0]
point = ["0 mm", "0 mm"]
slip = false
[[wall]]
normal = [0, 1]
point = ["0 mm", "0 mm"]
slip = true
tension = true
)"));
}

// A block driven obliquely onto a free-slip wall that releases tension: it slides along its
// images (the frictionless contact's colour gradients, which halo rows carry too).
TEST(RankIndependence, SlidingOnAWall) {
  expect_rank_independent(scene(R"(
[scene]
geometry = "planar"
spacing  = "50 um"
end_time = "1 us"
[[body]]
name = "block"
material = "aluminium-6061-t6"
x = ["0 mm", "2 mm"]
y = ["0 mm", "1 mm"]
velocity = ["800 m/s", "-500 m/s"]
[[wall]]
normal = [0, 1]
point = ["0 mm", "0 mm"]
slip = true
)"));
}

// Two glass blocks closing at 6 km/s: the inter-body constraint fires (contact_gap.hpp).
TEST(RankIndependence, ContactConstraint) {
  const Outcome s = expect_rank_independent(scene(R"(
[scene]
geometry = "planar"
spacing  = "50 um"
end_time = "1 us"
[[body]]
name = "left"
material = "soda-lime-glass"
x = ["-1 mm", "0 mm"]
y = ["0 mm", "1 mm"]
velocity = ["3000 m/s", "0 m/s"]
[[body]]
name = "right"
material = "soda-lime-glass"
x = ["0 mm", "1 mm"]
y = ["0 mm", "1 mm"]
velocity = ["-3000 m/s", "0 m/s"]
)"));
  if (Communicator::world().is_root()) {
    EXPECT_GT(s.impulses, 0u) << "the scene must exercise the constraint";
  }
}

}  // namespace
}  // namespace shard

// main: tests/parallel/mpi_gtest_main.cpp
