// Particle migration (migration.hpp).
#include "shard/parallel/migration.hpp"

#include <algorithm>
#include <numeric>

#include "shard/particles/field_registry.hpp"

namespace shard::parallel {

std::size_t record_doubles(const ParticleStore& s) {
  std::size_t n = std::size(kIdentityFields);
  for (const StoreField& f : kStoreFields)
    if (s.carries(f.carrier)) ++n;
  return n;
}

void pack_record(const ParticleStore& s, std::size_t k, std::vector<double>& out) {
  for (const StoreField& f : kStoreFields)
    if (s.carries(f.carrier)) out.push_back((s.*(f.member))[k]);
  // int32 values are exact in a double.
  for (const IdentityField& f : kIdentityFields) out.push_back(static_cast<double>((s.*(f.member))[k]));
}

void append_record(ParticleStore& s, const double* rec) {
  std::size_t q = 0;
  for (const StoreField& f : kStoreFields)
    if (s.carries(f.carrier)) (s.*(f.member)).push_back(rec[q++]);
  for (const IdentityField& f : kIdentityFields) (s.*(f.member)).push_back(static_cast<std::int32_t>(rec[q++]));
}

void append_records(ParticleStore& s, const std::vector<double>& buf) {
  const std::size_t L = record_doubles(s);
  for (std::size_t q = 0; q + L <= buf.size(); q += L) append_record(s, &buf[q]);
}

void keep_rows(ParticleStore& s, const std::vector<std::size_t>& keep) {
  for (const StoreField& f : kStoreFields) {
    if (!s.carries(f.carrier)) continue;
    std::vector<double>& v = s.*(f.member);
    std::vector<double> out(keep.size());
    for (std::size_t q = 0; q < keep.size(); ++q) out[q] = v[keep[q]];
    v.swap(out);
  }
  for (const IdentityField& f : kIdentityFields) {
    std::vector<std::int32_t>& v = s.*(f.member);
    std::vector<std::int32_t> out(keep.size());
    for (std::size_t q = 0; q < keep.size(); ++q) out[q] = v[keep[q]];
    v.swap(out);
  }
  s.n_owned = keep.size();
}

void migrate(const Communicator& comm, const Decomposition& d, ParticleStore& s, TrafficCounter* traffic) {
  s.clear_halo();
  const auto P = static_cast<std::size_t>(comm.size());
  std::vector<std::vector<double>> to(P);
  std::vector<std::size_t> stay;
  for (std::size_t k = 0; k < s.n_owned; ++k) {
    const int r = d.rank_of(s.x[k], s.y[k]);
    if (r == comm.rank())
      stay.push_back(k);
    else
      pack_record(s, k, to[static_cast<std::size_t>(r)]);
  }
  const std::vector<std::vector<double>> got = comm.exchange(to, nullptr, traffic);
  keep_rows(s, stay);
  for (const std::vector<double>& from : got) append_records(s, from);
  s.n_owned = s.x.size();
  sort_by_id(s);  // bodies contiguous, the serial order within a rank
}

void sort_by_id(ParticleStore& s) {
  std::vector<std::size_t> order(s.n_owned);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return s.id[a] < s.id[b]; });
  keep_rows(s, order);
}

}  // namespace shard::parallel
