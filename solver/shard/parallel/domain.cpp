// One rank's part of a decomposed run (domain.hpp).
#include "shard/parallel/domain.hpp"

#include <algorithm>
#include <chrono>
#include <limits>
#include <numeric>
#include <vector>

#include "shard/parallel/migration.hpp"

namespace shard::parallel {

void Domain::distribute(ParticleStore& s) {
  if (distributed_) return;
  distributed_ = true;
  const std::size_t n = s.n_owned;
  const auto P = static_cast<std::size_t>(comm_.size()), r = static_cast<std::size_t>(comm_.rank());
  s.clear_halo();
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return s.id[a] < s.id[b]; });
  const std::vector<std::size_t> keep(order.begin() + static_cast<std::ptrdiff_t>(n * r / P),
                                      order.begin() + static_cast<std::ptrdiff_t>(n * (r + 1) / P));
  keep_rows(s, keep);
  owned_ = s.n_owned;
}

void Domain::rebalance(ParticleStore& s, double range, const std::vector<std::int64_t>* costs) {
  const auto t0 = std::chrono::steady_clock::now();
  s.clear_halo();
  // Collective below: every rank passes costs, or none does (one per owned row).
  const bool have_costs = costs != nullptr;
  const bool weighted = have_costs && balance_ == Balance::cost;
  const Decomposition d =
      Decomposition::bisect(comm_, s.x.data(), s.y.data(), s.n_owned, weighted ? costs->data() : nullptr);
  // Each rank's cost in the new split (what the balance reached), before the particles move.
  weight_ = 0;
  if (have_costs) {
    std::vector<std::int64_t> part(static_cast<std::size_t>(comm_.size()), 0);
    for (std::size_t k = 0; k < s.n_owned; ++k) part[static_cast<std::size_t>(d.rank_of(s.x[k], s.y[k]))] += (*costs)[k];
    comm_.sum_in_place(part);
    weight_ = part[static_cast<std::size_t>(comm_.rank())];
  }
  migrate(comm_, d, s, &migration_);
  halo_.build(comm_, s, range);
  owned_ = s.n_owned;
  ++rebalances_;
  rebalance_seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

Agreed Domain::agree(const Agreed& mine) const {
  constexpr std::int64_t kNone = std::numeric_limits<std::int64_t>::max();
  const std::int64_t key = comm_.min(mine.raised ? mine.key : kNone);
  if (key == kNone) return {};
  const std::int64_t who = comm_.min(mine.raised && mine.key == key ? std::int64_t{comm_.rank()}
                                                                   : std::int64_t{comm_.size()});
  const int root = static_cast<int>(who);
  Agreed out;
  out.raised = true;
  out.key = key;
  out.text = comm_.broadcast(mine.text, root);
  out.body = comm_.broadcast(mine.body, root);
  out.field = comm_.broadcast(mine.field, root);
  out.value = comm_.broadcast_value(mine.value, root);
  return out;
}

DomainStats Domain::stats() const {
  DomainStats st;
  st.owned = owned_;
  st.halo_rows = halo_.rows();
  st.halo_sent = halo_.sent_rows();
  st.rebalances = rebalances_;
  st.weight = weight_;
  st.state = halo_.state_traffic();
  st.gradients = halo_.gradient_traffic();
  st.halo_build = halo_.build_traffic();
  st.migration = migration_;
  st.contact = contact_;
  st.rebalance_seconds = rebalance_seconds_;
  return st;
}

}  // namespace shard::parallel
