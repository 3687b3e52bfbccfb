// Collective checkpoints (output/checkpoint.hpp): K ranks, each holding only its own
// particles, write one file with parallel HDF5. The independent answer is the serial
// writer given the whole scene: the data read back must be the same bits (the rows are
// copied, never computed, so the tolerance is exact equality), in id order. A restart from
// the collective file must continue as the uninterrupted serial run, bit for bit (the
// rank-count independence of the step itself is test_rank_independence's).
//
// Run under `mpirun -np K` (tests/parallel/CMakeLists.txt); rank 0 runs the serial reference.
#include <gtest/gtest.h>
#include <mpi.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "glass_rods_scene.hpp"
#include "shard/output/atomic_file.hpp"
#include "shard/output/checkpoint.hpp"
#include "shard/parallel/gather.hpp"
#include "shard/particles/field_registry.hpp"
#include "shard/scene/case_parser.hpp"
#include "shard/scene/material_file.hpp"
#include "shard/simulation/simulation.hpp"

namespace shard {
namespace {

namespace fs = std::filesystem;
using output::Checkpoint;
using output::IoError;
using parallel::Communicator;

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

/// One scratch directory for every rank (rank 0 names and creates it), removed at the end.
class SharedDir {
 public:
  explicit SharedDir(const Communicator& comm) : comm_(comm) {
    std::string p;
    if (comm.is_root()) {
      p = (fs::temp_directory_path() / ("shard_collective_" + std::to_string(::getpid()) + "_" +
                                         std::to_string(counter_++)))
              .string();
      fs::remove_all(p);
      fs::create_directories(p);
    }
    path_ = comm.broadcast(p, 0);
  }
  ~SharedDir() {
    comm_.barrier();
    std::error_code ec;
    if (comm_.is_root()) fs::remove_all(path_, ec);
  }
  fs::path operator/(const std::string& s) const { return path_ / s; }
  const fs::path& path() const { return path_; }

 private:
  Communicator comm_;
  fs::path path_;
  static inline int counter_ = 0;
};

/// n particles, ids 0 … n − 1, every registry field carried, values distinct per field and row.
ParticleStore whole_scene(std::size_t n) {
  ParticleStore s;
  s.has_deviator = s.has_plastic = s.has_damage = s.has_temperature = s.has_nonlocal = true;
  s.resize_owned(n);
  int field = 0;
  for (const StoreField& f : kStoreFields) {
    if (!s.carries(f.carrier)) continue;
    ++field;
    for (std::size_t i = 0; i < n; ++i) (s.*(f.member))[i] = field * 1000.0 + static_cast<double>(i) / 7.0;
  }
  for (std::size_t i = 0; i < n; ++i) {
    s.body[i] = static_cast<std::int32_t>(i % 3);
    s.id[i] = static_cast<std::int32_t>(i);
  }
  return s;
}

/// Rows `rows` of `s`, in that order.
ParticleStore some_rows(const ParticleStore& s, const std::vector<std::size_t>& rows) {
  ParticleStore out;
  out.carry_like(s);
  out.resize_owned(rows.size());
  for (const StoreField& f : kStoreFields)
    if (s.carries(f.carrier))
      for (std::size_t q = 0; q < rows.size(); ++q) (out.*(f.member))[q] = (s.*(f.member))[rows[q]];
  for (const IdentityField& f : kIdentityFields)
    for (std::size_t q = 0; q < rows.size(); ++q) (out.*(f.member))[q] = (s.*(f.member))[rows[q]];
  return out;
}

/// Every stored field, the clock and the case text of two checkpoints: the same bits.
void expect_same_checkpoint(const Checkpoint& a, const Checkpoint& b) {
  EXPECT_TRUE(same_bits(a.time, b.time));
  EXPECT_TRUE(same_bits(a.dt, b.dt));
  EXPECT_EQ(a.step, b.step);
  EXPECT_EQ(a.geometry, b.geometry);
  EXPECT_EQ(a.case_toml, b.case_toml);
  ASSERT_EQ(a.store.n_owned, b.store.n_owned);
  for (const StoreField& f : kStoreFields) {
    if (!f.state || !a.store.carries(f.carrier)) continue;
    ASSERT_TRUE(b.store.carries(f.carrier)) << f.name;
    std::size_t differ = 0;
    for (std::size_t k = 0; k < a.store.n_owned; ++k)
      differ += !same_bits((a.store.*(f.member))[k], (b.store.*(f.member))[k]);
    EXPECT_EQ(differ, 0u) << "field " << f.name;
  }
  for (const IdentityField& f : kIdentityFields) EXPECT_EQ(a.store.*(f.member), b.store.*(f.member)) << f.name;
}

// Scattered, permuted rows and an empty rank: rank r holds the ids ≡ r (mod K − 1) in
// descending order, and the last rank none, so every rank's block of the file (its count
// of consecutive ids) comes from other ranks.
TEST(CollectiveCheckpoint, ScatteredRowsWriteTheSerialFile) {
  const Communicator world = Communicator::world();
  SharedDir dir(world);
  constexpr std::size_t N = 37;
  const ParticleStore all = whole_scene(N);
  const auto K = static_cast<std::size_t>(world.size());
  const auto r = static_cast<std::size_t>(world.rank());
  std::vector<std::size_t> rows;
  const std::size_t holders = K > 1 ? K - 1 : 1;
  if (r < holders)
    for (std::size_t i = N; i-- > 0;)
      if (i % holders == r) rows.push_back(i);
  const std::string toml = "[scene]\ntitle = \"collective\"\n";
  output::write_checkpoint(dir / "collective.h5", world, some_rows(all, rows), 1.25e-6, 321, 3.5e-10,
                           Geometry::axisymmetric, toml);
  if (world.is_root()) {
    output::write_checkpoint(dir / "serial.h5", all, 1.25e-6, 321, 3.5e-10, Geometry::axisymmetric, toml);
    expect_same_checkpoint(output::read_checkpoint(dir / "serial.h5"), output::read_checkpoint(dir / "collective.h5"));
    // Rank 0's temporary file was renamed: the directory holds the two checkpoints only.
    std::size_t files = 0;
    for (const auto& e : fs::directory_iterator(dir.path())) files += e.is_regular_file();
    EXPECT_EQ(files, 2u);
  }
  world.barrier();
}

// A failure on some ranks fails every rank at the same point (no hang) and replaces nothing:
// a particle id outside 0 … N − 1 on the last rank only, with an older file at the target.
TEST(CollectiveCheckpoint, AFailureOnOneRankFailsAllAndKeepsTheOldFile) {
  const Communicator world = Communicator::world();
  SharedDir dir(world);
  const fs::path target = dir / "t.h5";
  if (world.is_root()) std::ofstream(target) << "old";
  world.barrier();
  ParticleStore mine = some_rows(whole_scene(4), {0, 1, 2, 3});
  for (std::int32_t& id : mine.id) id += 4 * world.rank();  // ids 0 … 4K − 1 over the ranks
  if (world.rank() == world.size() - 1) mine.id[3] = 1000;  // … but one is out of range
  EXPECT_THROW(output::write_checkpoint(target, world, mine, 0, 0, 0, Geometry::planar, ""), IoError);
  // A directory that does not exist: the file cannot be created on any rank.
  EXPECT_THROW(output::write_checkpoint(dir / "no_dir" / "t.h5", world, some_rows(whole_scene(4), {}), 0, 0, 0,
                                        Geometry::planar, ""),
               IoError);
  world.barrier();
  if (world.is_root()) {
    std::ifstream in(target);
    std::string text;
    in >> text;
    EXPECT_EQ(text, "old");
    std::size_t files = 0;
    for (const auto& e : fs::directory_iterator(dir.path())) files += e.is_regular_file();
    EXPECT_EQ(files, 1u) << "a temporary file was left behind";
  }
}

// A decomposed run's checkpoint: the serial run's file, and a restart from it (on the same
// ranks) continues as the uninterrupted serial run. The axisymmetric glass rods, coarse,
// with the axis, JH-2 damage and particles changing ranks (test_rank_independence's scene).
Case glass_rods() {
  return parse_case_text(test::glass_rods_text(), "collective_test.toml", {}, load_material_library(SHARD_TEST_MATERIALS_DIR));
}

TEST(CollectiveCheckpoint, DecomposedRunWritesTheSerialFileAndRestartsFromIt) {
  constexpr int kBefore = 25, kAfter = 15;  // list rebuilds and migrations on both sides
  const Communicator world = Communicator::world();
  SharedDir dir(world);
  const Case c = glass_rods();
  ParticleStore uninterrupted;
  if (world.is_root()) {
    Simulation serial(c, Communicator{});
    for (int k = 0; k < kBefore; ++k) serial.advance();
    output::write_checkpoint(dir / "serial.h5", serial);
    for (int k = 0; k < kAfter; ++k) serial.advance();
    uninterrupted = serial.particles();
    EXPECT_GT(serial.sums().max_D, 0.0) << "the scene must carry damage into the checkpoint";
  }
  {
    Simulation sim(c, world);
    for (int k = 0; k < kBefore; ++k) sim.advance();
    output::write_checkpoint(dir / "collective.h5", sim);
  }
  if (world.is_root())
    expect_same_checkpoint(output::read_checkpoint(dir / "serial.h5"), output::read_checkpoint(dir / "collective.h5"));
  // Every rank reads the collective file into the whole scene, as `shard run --restart` does.
  Simulation again(c, world);
  output::restore_checkpoint(again, output::read_checkpoint(dir / "collective.h5"));
  for (int k = 0; k < kAfter; ++k) again.advance();
  const ParticleStore got = again.distributed() ? parallel::gather_by_id(world, again.particles()) : again.particles();
  if (!world.is_root()) return;
  ASSERT_EQ(got.n_owned, uninterrupted.n_owned);
  EXPECT_EQ(got.id, std::vector<std::int32_t>(uninterrupted.id.begin(), uninterrupted.id.begin() + static_cast<std::ptrdiff_t>(got.n_owned)));
  for (const StoreField& f : kStoreFields) {
    if (!uninterrupted.carries(f.carrier)) continue;
    std::size_t differ = 0;
    for (std::size_t k = 0; k < got.n_owned; ++k)
      differ += !same_bits((got.*(f.member))[k], (uninterrupted.*(f.member))[k]);
    EXPECT_EQ(differ, 0u) << "field " << f.name << " after the restart";
  }
}

}  // namespace
}  // namespace shard

// main: tests/parallel/mpi_gtest_main.cpp
