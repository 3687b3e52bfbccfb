#pragma once
// HDF5 checkpoints (interface.md DIR/checkpoints/t_<time>.h5): the full restartable state.
//
// Layout (h5dump-readable):
//   /                     attributes: format = "shard-checkpoint", format_version = 1,
//                         shard_version, time [s], step, dt [s], geometry,
//                         n_owned, has_deviator, has_plastic, has_damage, has_temperature,
//                         has_nonlocal (0/1; has_temperature, has_nonlocal absent in older
//                         files = 0)
//   /case_toml            scalar string: the case as run (Case::as_run_toml)
//   /particles/<field>    1-D dataset, n_owned entries, attribute "units" (string):
//                         every state field of the registry the store carries
//                         (particles/field_registry.hpp: x y vx vy mass rho e P cL cS,
//                         sxx syy sxy szz with has_deviator, eps_p with has_plastic,
//                         D dP sig_e sig_e_prev with has_damage, temperature with
//                         has_temperature, damage_driver with has_nonlocal), and body, id.
// Images and halo copies are not stored: they are rebuilt from the owned particles.
// Rows are in id order, whoever writes them. Written to a temporary name and renamed
// (atomic_file.hpp).
//
// A decomposed run writes the file collectively with parallel HDF5 (the MPI-IO driver):
// every rank makes the same metadata calls, and writes the rows of a consecutive block of
// ids (parallel/id_blocks.hpp) as a hyperslab of one collective H5Dwrite per dataset; rank
// 0 renames the file after every rank has closed it. The data are those of the file a serial
// run writes (h5diff finds no difference), so a restart reads it on any rank count.
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "shard/output/atomic_file.hpp"  // IoError
#include "shard/core/types.hpp"
#include "shard/parallel/communicator.hpp"
#include "shard/particles/particle_store.hpp"

namespace shard {
class Simulation;
}

namespace shard::output {

/// A checkpoint that cannot be used for the case at hand (CLI: input error, exit 2).
struct CheckpointMismatch : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct Checkpoint {
  ParticleStore store;  // owned particles only
  double time = 0, dt = 0;
  std::int64_t step = 0;
  Geometry geometry = Geometry::planar;
  std::string case_toml, shard_version;
};

/// Write the owned particles of `store` and the clock to `path` atomically. Throws IoError.
void write_checkpoint(const std::filesystem::path& path, const ParticleStore& store, double time,
                      std::int64_t step, double dt, Geometry geometry, const std::string& case_toml);
/// Collective over `comm`: every rank passes its owned particles (ids 0 … N − 1 over all
/// ranks, each once, in any order), and one file holds them all in id order (on one rank, the
/// function above after sorting by id). Throws IoError on every rank alike.
void write_checkpoint(const std::filesystem::path& path, const parallel::Communicator& comm,
                      const ParticleStore& owned, double time, std::int64_t step, double dt,
                      Geometry geometry, const std::string& case_toml);
/// Convenience: the simulation's state (collective when it is decomposed).
void write_checkpoint(const std::filesystem::path& path, const Simulation& sim);

/// Read a checkpoint. Throws IoError if it cannot be read or is not a Shard checkpoint.
Checkpoint read_checkpoint(const std::filesystem::path& path);

/// Put a checkpoint's state into a simulation built from the same case: the owned particle
/// count, ids and body indices must match and the deviator/damage arrays must agree (else
/// CheckpointMismatch); then the owned arrays are replaced, halo rows dropped (neighbour
/// lists and images are rebuilt by the next step) and the clock set.
void restore_checkpoint(Simulation& sim, const Checkpoint& cp);

}  // namespace shard::output
