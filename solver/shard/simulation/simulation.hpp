#pragma once
// The simulation: a built scene plus its integrator. Owns the particle store, the
// materials of its bodies and the neighbour structures. Knows nothing about files.
#include <cstdint>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "shard/integration/time_step.hpp"
#include "shard/materials/material.hpp"
#include "shard/parallel/communicator.hpp"
#include "shard/parallel/domain.hpp"
#include "shard/particles/particle_store.hpp"
#include "shard/scene/case.hpp"
#include "shard/simulation/step_profile.hpp"

namespace shard {

/// Global sums for history.csv and conservation checks (interface.md "Run directory").
/// Planar: per unit depth; axisymmetric: the whole ring (3D) quantities, p_y ≡ 0 by symmetry.
struct GlobalSums {
  double mass = 0;
  double px = 0, py = 0;  // linear momentum
  double kinetic = 0, internal = 0, total = 0;
  double max_D = 0;            // largest damage (0 without brittle bodies)
  double failed_fraction = 0;  // mass fraction with D >= 0.99
};

/// A numerical failure (method/CLI: exit 3) with a one-line diagnosis.
struct NumericalFailure : std::runtime_error {
  std::int64_t particle = -1;  // original particle id (-1 if global)
  std::string body, field;
  double value = 0;
  std::int64_t step = 0;
  double time = 0;
  NumericalFailure(const std::string& what, std::int64_t particle_, std::string body_,
                   std::string field_, double value_, std::int64_t step_, double time_)
      : std::runtime_error(what), particle(particle_), body(std::move(body_)),
        field(std::move(field_)), value(value_), step(step_), time(time_) {}
};

/// Neighbour-list occupancy (benchmarks): slots per owned particle in the lists as built
/// (support + skin, padded to blocks) and in the last stage's active lists (within the support,
/// padded to blocks), and the pairs within the support themselves (no padding).
struct NeighbourStats {
  double listed_per_particle = 0, active_per_particle = 0, pairs_per_particle = 0;
};

/// Summary of what a body uses (for `shard check`).
struct BodyInfo {
  std::string name, material;
  std::size_t first = 0, count = 0;  // owned particle range [first, first+count)
  EosKind eos = EosKind::linear;
  StrengthKind strength = StrengthKind::none;
};

/// A Lagrangian gauge: the owned particle ids it averages over (fixed at t = 0).
struct ProbeGauge {
  std::string name;
  std::vector<std::int32_t> ids;  // original particle ids
};

/// Probe sample: averages over the gauge's particles (interface.md probe CSV columns).
/// sxx, syy, sxy are the full Cauchy stress σ = −P I + S (tension positive), Pa.
struct ProbeSample {
  double x = 0, y = 0, vx = 0, vy = 0, pressure = 0, sxx = 0, syy = 0, sxy = 0, D = 0;
};

class Simulation {
 public:
  /// Build the scene from a validated case (lattice fill, ghosts, initial EOS state).
  /// With a communicator of several ranks (parallel/communicator.hpp), every rank builds the
  /// whole scene and the first step (or distribute()) splits it: a decomposed run whose
  /// particles and fields are those of the serial run, whatever the rank count.
  explicit Simulation(const Case& c, parallel::Communicator comm = {});
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  /// Advance one time step (method.md §8). Throws NumericalFailure on NaN/Inf,
  /// non-positive density, a particle out of every body's reach (reach.hpp) or a collapsed
  /// time step; the state is then the last good one.
  /// `max_dt` caps the step so a caller can land exactly on output or end times.
  void advance(double max_dt = std::numeric_limits<double>::infinity());

  double time() const { return time_; }
  std::int64_t step() const { return step_; }
  double last_dt() const { return last_dt_; }
  /// Inter-body non-penetration impulses applied by this object's steps (contact_gap.hpp);
  /// not part of the state, so a restarted run counts from its restart.
  std::size_t contact_impulses() const { return contact_impulses_; }
  /// Wall time of this object's steps by phase (step_profile.hpp; not part of the state).
  const StepProfile& profile() const { return profile_; }
  /// Neighbour-list builds so far (neighbour_schedule.hpp; not part of the state).
  std::size_t neighbour_builds() const;
  NeighbourStats neighbour_stats() const;
  /// Bytes of the neighbour lists and pair inputs (for the benchmarks and `shard check`).
  std::size_t interaction_bytes() const;
  /// The time step the next advance() would take (CFL, method.md §8).
  double next_dt() const;
  /// What set the last step (particle row and bound; not part of the state).
  const StepVote& last_vote() const { return last_vote_; }
  /// Neighbours listed for owned row k at the last rebuild (within support + skin).
  int listed_neighbours(std::size_t k) const;
  /// |a| of owned row k from the last stage evaluated (the corrector's rates).
  double stage_acceleration(std::size_t k) const;

  const Case& scene_case() const { return case_; }
  const ParticleStore& particles() const { return store_; }
  /// The state, to set by hand (tests, studies). The health check's energy test assumes the
  /// stress-free reference start the scene builder makes (e ≥ 0 is then a bound); a state set
  /// by hand may hold elastic energy that e does not count, so the test is off from then on.
  ParticleStore& particles_mutable() {
    energy_test_ = false;
    return store_;
  }
  const std::vector<Material>& materials() const { return materials_; }  // one per body
  const std::vector<BodyInfo>& bodies() const { return bodies_; }
  const std::vector<ProbeGauge>& probes() const { return probes_; }

  GlobalSums sums() const;
  ProbeSample sample(const ProbeGauge& g) const;

  /// Restore time and step (for restarts); the store must already hold the state.
  void set_clock(double time, std::int64_t step, double last_dt);

  // --- ranks (parallel/domain.hpp). Until distribute() every rank holds the whole scene
  // (so a checkpoint can be restored into it); afterwards particles() holds this rank's
  // owned particles and its halo copies. sums(), sample(), next_dt() and advance() are then
  // collective: every rank must call them.
  const parallel::Communicator& comm() const { return comm_; }
  /// Split the scene over the ranks (idempotent; a no-op on one rank).
  void distribute();
  bool distributed() const;
  /// Particles of the whole scene (every rank).
  std::size_t global_particles() const { return global_particles_; }
  /// Per-rank halo sizes and traffic (zeros on one rank).
  parallel::DomainStats domain_stats() const;
  /// What the ranks' parts balance (parallel/domain.hpp; default: the particle count).
  /// Only where particles live depends on it, never the results.
  void set_balance(parallel::Balance b);

 private:
  /// The health check's energy test (simulation.cpp): a diagnosis if the owned particles'
  /// internal energy Σ m e is negative beyond round-off against their kinetic energy, else
  /// nothing raised.
  parallel::Agreed negative_internal_energy(const ParticleStore& s, double internal, double kinetic,
                                            std::int64_t step, double time) const;

  struct Impl;
  parallel::Communicator comm_;
  std::size_t global_particles_ = 0;
  Case case_;
  ParticleStore store_;
  std::vector<Material> materials_;
  std::vector<BodyInfo> bodies_;
  std::vector<ProbeGauge> probes_;
  double time_ = 0;
  std::int64_t step_ = 0;
  double last_dt_ = 0;
  double dt0_ = 0;
  std::size_t contact_impulses_ = 0;
  bool energy_test_ = true;  // particles_mutable() turns it off
  StepVote last_vote_;
  StepProfile profile_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace shard
