// Whole-scene views (gather.hpp).
#include "shard/parallel/gather.hpp"

#include <algorithm>
#include <numeric>

#include "shard/parallel/migration.hpp"

namespace shard::parallel {

ParticleStore gather_by_id(const Communicator& comm, const ParticleStore& s,
                           const std::vector<std::size_t>* rows, int root) {
  std::vector<double> mine;
  const std::size_t L = record_doubles(s);
  if (rows) {
    for (std::size_t k : *rows) pack_record(s, k, mine);
  } else {
    mine.reserve(s.n_owned * L);
    for (std::size_t k = 0; k < s.n_owned; ++k) pack_record(s, k, mine);
  }
  const std::vector<double> all = comm.gather(mine, root);
  ParticleStore out;
  out.carry_like(s);
  out.resize_owned(0);
  append_records(out, all);
  out.n_owned = out.x.size();
  sort_by_id(out);
  return out;
}

ParticleStore gather_fields_by_id(const Communicator& comm, const ParticleStore& s,
                                  const std::vector<FieldMember>& fields, int root) {
  const std::size_t L = fields.size() + 1;  // the fields, then the id
  std::vector<double> mine;
  mine.reserve(s.n_owned * L);
  for (std::size_t k = 0; k < s.n_owned; ++k) {
    for (FieldMember f : fields) mine.push_back((s.*f)[k]);
    mine.push_back(static_cast<double>(s.id[k]));
  }
  const std::vector<double> all = comm.gather(mine, root);
  ParticleStore out;
  out.carry_like(s);
  const std::size_t n = all.size() / L;
  // Rows sorted by id (ids are unique): sort the row order, then fill.
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return all[a * L + L - 1] < all[b * L + L - 1]; });
  out.n_owned = n;
  out.id.resize(n);
  for (std::size_t f = 0; f < fields.size(); ++f) (out.*fields[f]).resize(n);
  for (std::size_t q = 0; q < n; ++q) {
    const double* row = &all[order[q] * L];
    for (std::size_t f = 0; f < fields.size(); ++f) (out.*fields[f])[q] = row[f];
    out.id[q] = static_cast<std::int32_t>(row[L - 1]);
  }
  return out;
}

std::size_t owned_row(const ParticleStore& s, std::int32_t id) {
  const auto end = s.id.begin() + static_cast<std::ptrdiff_t>(s.n_owned);
  const auto it = std::lower_bound(s.id.begin(), end, id);
  return it != end && *it == id ? static_cast<std::size_t>(it - s.id.begin()) : s.n_owned;
}

}  // namespace shard::parallel
