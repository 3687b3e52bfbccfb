#pragma once
// The owned particles of every rank redistributed into consecutive blocks of global ids, for
// a collective write of one file in the serial order (output/checkpoint.hpp): rank r gets
// the ids [o_r, o_r + n_r), where n_r is its owned count (the volume each rank writes does
// not change) and o_r the exclusive prefix sum of the counts, so its rows go to rows
// [o_r, o_r + n_r) of every dataset: one hyperslab per rank. Ids are the particle's row in
// the scene built at t = 0 (scene_builder.cpp), 0 … N − 1, and never change.
#include <cstddef>
#include <cstdint>

#include "shard/parallel/communicator.hpp"
#include "shard/particles/particle_store.hpp"

namespace shard::parallel {

struct IdBlock {
  ParticleStore rows;       // ids offset … offset + rows.n_owned − 1, in id order
  std::size_t offset = 0;   // the first id (= the first file row) of this rank
  std::size_t total = 0;    // N, every rank's owned count summed
};

/// Collective. Throws std::runtime_error on every rank if the ids are not 0 … N − 1.
IdBlock id_block(const Communicator& comm, const ParticleStore& s);

}  // namespace shard::parallel
