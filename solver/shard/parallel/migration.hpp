#pragma once
// Particle migration between ranks: every owned particle moves, with every field of the
// registry the store carries (field_registry.hpp) and its identity, to the rank the
// decomposition gives its position. The owned rows of each rank end sorted by global id, so
// the bodies (whose ids are consecutive) stay contiguous and a body's update loop is a range.
#include "shard/parallel/communicator.hpp"
#include "shard/parallel/decomposition.hpp"
#include "shard/particles/particle_store.hpp"

namespace shard::parallel {

/// Move the owned particles of `s` to their ranks (collective); drops the halo rows.
void migrate(const Communicator& comm, const Decomposition& d, ParticleStore& s,
             TrafficCounter* traffic = nullptr);

/// Keep only the owned rows `keep` (indices, in the order given) of `s`; drops the halo rows.
void keep_rows(ParticleStore& s, const std::vector<std::size_t>& keep);
/// Put the owned rows of `s` in id order (ids are unique); drops the halo rows.
void sort_by_id(ParticleStore& s);

/// Rows of `s` packed as records of doubles (carried store fields, then body and id) and
/// appended back; the record length is record_doubles(s).
std::size_t record_doubles(const ParticleStore& s);
void pack_record(const ParticleStore& s, std::size_t k, std::vector<double>& out);
void append_record(ParticleStore& s, const double* rec);
/// Append every whole record of `buf` (records of record_doubles(s)) as owned-array rows.
void append_records(ParticleStore& s, const std::vector<double>& buf);

}  // namespace shard::parallel
