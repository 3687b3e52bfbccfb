#pragma once
// One rate evaluation of the step (the data flow of a stage, in the order data moves):
//   neighbours  cell list → full, key-sorted lists and the image choice (at rebuilds)
//   pack        owned and halo rows of the pair inputs from the store
//   images      wall, axis and symmetry images of local rows
//   gradients   corrected gradients of owned rows; images (and halo rows) get theirs
//   pairs       the pair pass, the deviator's gradient, the hoop terms → Rates
// Simulation runs it twice per step (predictor–corrector, method.md §8); the tests run it
// on built scenes (tests/numerics/rate_probe.hpp).
#include <functional>

#include "shard/boundaries/images.hpp"
#include "shard/interaction/pair_inputs.hpp"
#include "shard/interaction/rates.hpp"
#include "shard/particles/neighbour_list.hpp"
#include "shard/particles/particle_store.hpp"
#include "shard/simulation/simulation.hpp"
#include "shard/simulation/step_profile.hpp"

namespace shard {

/// Fills the gradients of the halo rows [n_owned, n_local) of the pair inputs after the
/// gradient pass (their owners compute them: an MPI exchange, or a test's copy).
using HaloGradients = std::function<void(PairInputs&)>;

class RateStage {
 public:
  RateStage(const InteractionOptions& opt, const Kernel& kernel, Geometry g,
            const std::vector<WallSpec>& walls, PassWidth width = PassWidth::simd);

  /// Rebuild the neighbour lists and the image choice for the store's current positions:
  /// every pair closer than `cutoff` is listed (cutoff = support + skin).
  void rebuild(const ParticleStore& s, double time, double cutoff);
  /// The rates of the store's owned particles at its current state (rebuild() first, and
  /// again whenever a particle may have moved by half the skin).
  /// `profile`, if given, gets the pack, gradient and pair times added.
  void evaluate(const ParticleStore& s, double time, Rates& out, const HaloGradients& halo = {},
                StepProfile* profile = nullptr);

  const NeighbourList& neighbours() const { return list_; }
  const ActiveNeighbours& active() const { return active_; }
  const PairInputs& inputs() const { return inputs_; }
  const Images& images() const { return images_; }
  const InteractionDriver& driver() const { return driver_; }
  /// Slots per owned particle: as listed, and active at the last gradient pass.
  NeighbourStats stats() const;
  std::size_t bytes() const { return inputs_.bytes() + list_.bytes() + active_.bytes(); }

 private:
  void pack(const ParticleStore& s, double time);

  InteractionDriver driver_;
  Images images_;
  PairInputs inputs_;
  NeighbourList list_;
  ActiveNeighbours active_;
  NeighbourWorkspace work_;
  std::vector<double> xs_, ys_;  // row positions for the neighbour search
  std::vector<std::int64_t> keys_;
};

}  // namespace shard
