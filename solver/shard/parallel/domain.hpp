#pragma once
// One rank's part of a decomposed run: what Simulation holds to run on several ranks
// (architecture.md "Ranks"). Everything a step exchanges goes through here:
//   distribute   every rank starts from the whole scene (built or restored) and keeps a slice;
//   rebalance    at every neighbour-list rebuild: bisection by count or by a per-particle
//                cost (decomposition.hpp), migration (migration.hpp), halo choice (halo.hpp);
//   refresh_*    halo state before each pass that reads neighbours, halo gradients between
//                the gradient and pair passes;
//   agree        one answer for every rank to a question some ranks raise (a failure, its
//                diagnosis), so a fault on one rank stops all of them together.
// A serial run has no Domain at all.
#include <cstdint>
#include <string>
#include <vector>

#include "shard/parallel/communicator.hpp"
#include "shard/parallel/decomposition.hpp"
#include "shard/parallel/halo.hpp"

namespace shard::parallel {

/// What the bisection balances: the particle count, or the particles' costs (weights the
/// caller measures, e.g. particle_cost.hpp). The split never changes the results.
enum class Balance { count, cost };

/// Per-rank traffic and sizes (benchmarks, `summary.json`).
struct DomainStats {
  std::size_t owned = 0, halo_rows = 0, halo_sent = 0, rebalances = 0;
  std::int64_t weight = 0;  // this rank's summed particle cost at the last rebalance (0: none given)
  TrafficCounter state, gradients, migration, halo_build, contact;
  double rebalance_seconds = 0;  // bisection, migration and halo choice, wall time
};

/// A diagnosis agreed by every rank: the one of the lowest key (e.g. particle id).
struct Agreed {
  bool raised = false;
  std::int64_t key = 0;
  std::string text, body, field;
  double value = 0;
};

class Domain {
 public:
  explicit Domain(Communicator comm) : comm_(comm) {}

  const Communicator& comm() const { return comm_; }
  bool distributed() const { return distributed_; }

  /// Keep this rank's share [r N/P, (r+1) N/P) of a store that holds the whole scene on
  /// every rank, in id order (the next rebalance moves particles to their parts).
  void distribute(ParticleStore& s);
  /// Decompose, migrate and choose the halo for interaction range `range` (collective).
  /// `costs` (one per owned row, > 0; particle_cost.hpp) are what Balance::cost balances;
  /// with either balance they give stats().weight. Without them the split is by count.
  /// Every rank passes costs, or none does.
  void rebalance(ParticleStore& s, double range, const std::vector<std::int64_t>* costs = nullptr);
  void set_balance(Balance b) { balance_ = b; }
  Balance balance() const { return balance_; }
  void refresh_state(ParticleStore& s) { halo_.refresh_state(comm_, s); }
  void refresh_gradients(PairInputs& t) { halo_.refresh_gradients(comm_, t); }

  /// Collective: if any rank raises (raised = true, with its key and diagnosis), every rank
  /// gets the diagnosis of the lowest key (ties: the lowest rank).
  Agreed agree(const Agreed& mine) const;

  DomainStats stats() const;
  TrafficCounter& contact_traffic() { return contact_; }

 private:
  Communicator comm_;
  Halo halo_;
  bool distributed_ = false;
  std::size_t owned_ = 0, rebalances_ = 0;
  std::int64_t weight_ = 0;
  Balance balance_ = Balance::count;
  double rebalance_seconds_ = 0;
  TrafficCounter migration_, contact_;
};

}  // namespace shard::parallel
