// The Simulation side of checkpoints (checkpoint.hpp): kept apart from the HDF5 reader and
// writer so those link without the numerical core.
#include <algorithm>
#include <string>
#include <vector>

#include "shard/output/checkpoint.hpp"
#include "shard/particles/field_registry.hpp"
#include "shard/simulation/simulation.hpp"

namespace shard::output {

void write_checkpoint(const std::filesystem::path& path, const Simulation& sim) {
  if (sim.distributed())
    write_checkpoint(path, sim.comm(), sim.particles(), sim.time(), sim.step(), sim.last_dt(),
                     sim.scene_case().scene.geometry, sim.scene_case().as_run_toml);
  else
    write_checkpoint(path, sim.particles(), sim.time(), sim.step(), sim.last_dt(), sim.scene_case().scene.geometry,
                     sim.scene_case().as_run_toml);
}

void restore_checkpoint(Simulation& sim, const Checkpoint& cp) {
  ParticleStore& s = sim.particles_mutable();
  const ParticleStore& c = cp.store;
  auto mismatch = [](const std::string& what) {
    throw CheckpointMismatch("checkpoint does not match the case: " + what);
  };
  if (cp.geometry != sim.scene_case().scene.geometry) mismatch("geometry differs");
  if (c.n_owned != s.n_owned)
    mismatch(std::to_string(c.n_owned) + " particles in the checkpoint, " + std::to_string(s.n_owned) +
             " in the case");
  if (c.has_deviator != s.has_deviator) mismatch("deviatoric stress present in one and not the other");
  if (c.has_damage != s.has_damage) mismatch("damage state present in one and not the other");
  if (c.has_temperature != s.has_temperature) mismatch("temperature present in one and not the other");
  if (c.has_nonlocal != s.has_nonlocal) mismatch("nonlocal damage present in one and not the other");
  // Particles may have been reordered since t = 0 (ids are stable): match bodies by id.
  const std::size_t n = s.n_owned;
  std::int32_t max_id = -1;
  for (std::size_t i = 0; i < n; ++i) max_id = std::max(max_id, s.id[i]);
  std::vector<std::int32_t> body_of_id(static_cast<std::size_t>(max_id + 1), -1);
  for (std::size_t i = 0; i < n; ++i) body_of_id[static_cast<std::size_t>(s.id[i])] = s.body[i];
  std::vector<char> seen(body_of_id.size(), 0);
  for (std::size_t i = 0; i < n; ++i) {
    const std::int32_t id = c.id[i];
    if (id < 0 || id > max_id || body_of_id[static_cast<std::size_t>(id)] < 0)
      mismatch("particle id " + std::to_string(id) + " is not in the case");
    if (seen[static_cast<std::size_t>(id)]++) mismatch("particle id " + std::to_string(id) + " appears twice");
    if (body_of_id[static_cast<std::size_t>(id)] != c.body[i])
      mismatch("particle id " + std::to_string(id) + " belongs to another body");
  }
  s.clear_halo();
  for (const StoreField& f : kStoreFields) {
    if (!f.state || !s.carries(f.carrier)) continue;
    // Checkpoints written before plastic strain was a field of its own carry it only with
    // damage: a von Mises body then restarts from ε_p = 0, as those runs had it.
    if (!c.carries(f.carrier)) {
      (s.*(f.member)).assign(n, 0.0);
      continue;
    }
    s.*(f.member) = c.*(f.member);
  }
  for (const IdentityField& f : kIdentityFields) s.*(f.member) = c.*(f.member);
  sim.set_clock(cp.time, cp.step, cp.dt);
}

}  // namespace shard::output
