#pragma once
// Halo copies (architecture.md "Ranks"): every rank receives, as halo rows of its store
// (ParticleStore::add_halo layout), the owned particles of the other ranks within the
// interaction range (support + skin) of its own part, chosen when the neighbour lists are
// rebuilt and kept until the next rebuild, exactly like the lists (neighbour_schedule.hpp).
// Between rebuilds the copies are refreshed from their owners:
//   refresh_state      the registry's halo fields (field_registry.hpp), before every pass
//                      that reads neighbours (both stages; the contact constraint);
//   refresh_gradients  the owners' corrected and colour gradients (PairRow::g,
//                      PairInputs::plane_colour and body_colour), between the gradient
//                      pass and the pair pass (stage.hpp's HaloGradients hook).
// A halo row carries its owner's values bit for bit, so the pair sums of a rank are those
// of the serial run.
//
// The range test uses the other rank's bounding box: every particle within `range` of any
// particle of rank r is within `range` of r's box, so r sees all it could list (and images
// of halo rows across walls and the axis are made from the halo rows themselves).
#include <cstddef>
#include <vector>

#include "shard/interaction/pair_inputs.hpp"
#include "shard/parallel/communicator.hpp"
#include "shard/particles/particle_store.hpp"

namespace shard::parallel {

class Halo {
 public:
  /// Choose and fetch the halo rows of `s` (owned rows only on entry; collective).
  void build(const Communicator& comm, ParticleStore& s, double range);
  /// Refresh the halo rows' state from their owners (collective).
  void refresh_state(const Communicator& comm, ParticleStore& s);
  /// Refresh the halo rows' gradients in the pair inputs from their owners (collective).
  void refresh_gradients(const Communicator& comm, PairInputs& t);

  std::size_t rows() const { return rows_; }
  /// Halo rows sent to other ranks at the last build (a particle counts once per rank).
  std::size_t sent_rows() const;
  const TrafficCounter& state_traffic() const { return state_; }
  const TrafficCounter& gradient_traffic() const { return gradients_; }
  const TrafficCounter& build_traffic() const { return build_; }

 private:
  std::vector<std::vector<std::size_t>> send_;  // per rank: my owned rows it receives
  std::vector<std::size_t> recv_;               // per rank: rows it sends me, in row order
  std::size_t rows_ = 0;
  TrafficCounter state_, gradients_, build_;
};

}  // namespace shard::parallel
