// Consecutive id blocks (id_blocks.hpp).
#include "shard/parallel/id_blocks.hpp"

#include <algorithm>
#include <stdexcept>
#include <vector>

#include "shard/parallel/migration.hpp"

namespace shard::parallel {

IdBlock id_block(const Communicator& comm, const ParticleStore& s) {
  const std::vector<std::int64_t> counts =
      comm.all_gather(std::vector<std::int64_t>{static_cast<std::int64_t>(s.n_owned)});
  const auto P = static_cast<std::size_t>(comm.size());
  std::vector<std::int64_t> first(P + 1, 0);  // exclusive prefix sum: block r is [first[r], first[r+1])
  for (std::size_t r = 0; r < P; ++r) first[r + 1] = first[r] + counts[r];
  IdBlock out;
  out.total = static_cast<std::size_t>(first[P]);
  out.offset = static_cast<std::size_t>(first[static_cast<std::size_t>(comm.rank())]);
  std::vector<std::vector<double>> to(P);
  bool bad_id = false;
  for (std::size_t k = 0; k < s.n_owned; ++k) {
    const std::int64_t id = s.id[k];
    if (id < 0 || id >= first[P]) {
      bad_id = true;
      continue;
    }
    // The block holding id: the last r with first[r] <= id (empty blocks are skipped).
    const auto r = static_cast<std::size_t>(std::upper_bound(first.begin(), first.end(), id) - first.begin() - 1);
    pack_record(s, k, to[r]);
  }
  const std::vector<std::vector<double>> got = comm.exchange(to);
  ParticleStore& b = out.rows;
  b.carry_like(s);
  b.resize_owned(0);
  for (const std::vector<double>& from : got) append_records(b, from);
  b.n_owned = b.x.size();
  sort_by_id(b);
  // Every id once: the block is then exactly offset, offset + 1, …
  bool holes = b.n_owned != static_cast<std::size_t>(counts[static_cast<std::size_t>(comm.rank())]);
  for (std::size_t q = 0; q < b.n_owned && !holes; ++q)
    holes = b.id[q] != static_cast<std::int64_t>(out.offset + q);
  if (comm.any(bad_id || holes))
    throw std::runtime_error("particle ids are not 0 … " + std::to_string(out.total - 1) +
                             ", each once: no id-ordered collective write");
  return out;
}

}  // namespace shard::parallel
