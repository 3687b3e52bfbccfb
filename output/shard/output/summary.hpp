#pragma once
// summary.json: what a finished (or failed) run did, for scripts and people. Written
// atomically once at the end of a run.
//
// {
//   "status": "completed" | "failed" | "interrupted",
//   "version": "0.1.0",
//   "title": "...", "case": "path/of/case.toml",
//   "particles": N, "threads": T,
//   "steps": S,                    // steps taken by this invocation
//   "final_step": K,               // the step counter at the end (includes restarted steps)
//   "final_time": t, "end_time": t_end,
//   "wall_seconds": w, "particle_steps_per_second": N*S/w,
//   "frames": F,
//   "conservation_errors": {       // relative changes from the first to the last sample
//     "mass": |Δm|/m0,
//     "momentum": |Δp|/p_ref over the conserved components only, null if there are none,
//     "energy": |ΔE|/E_ref, null if a wall moves },
//   "conservation_notes": { "momentum": "...", "energy": "..." },  // what is left out and why
//   "units": { "time": "s", "mass": "kg/m" | "kg", ... },        // of the numbers above
//   "initial": {history sums}, "final": {history sums},
//   "failure": { "message", "particle", "body", "field", "value", "step", "time" }  // failed only
// }
// p_ref = max(|p0|, sqrt(2 m0 |E0|)) and E_ref = |E0| (1 where those are 0). A wall takes up
// momentum along its normal (and, without slip, along itself too), the radial momentum of
// axisymmetric rings is not conserved (the hoop stress), and a moving wall does work:
// conservation_scope() says which of the sums a scene conserves.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "shard/output/atomic_file.hpp"  // IoError
#include "shard/simulation/simulation.hpp"

namespace shard::output {

struct FailureInfo {
  std::string message;
  std::int64_t particle = -1;
  std::string body, field;
  double value = 0;
  std::int64_t step = 0;
  double time = 0;
};

struct ConservationErrors {
  double mass = 0, momentum = 0, energy = 0;
};

/// Which global sums a scene conserves (docs/outputs.md "summary.json").
struct ConservationScope {
  bool px = true, py = true, energy = true;
  std::string momentum_note, energy_note;  // why a sum is left out ("" if it is not)
};
/// From the scene's geometry and walls: a free-slip wall takes momentum along its normal, a
/// no-slip wall along both axes; axisymmetric scenes do not conserve py (radial); a moving
/// wall does work.
ConservationScope conservation_scope(const Case& c);

/// Relative changes between two GlobalSums (see the header comment for the references),
/// momentum over the components `scope` conserves.
ConservationErrors conservation_errors(const GlobalSums& initial, const GlobalSums& final_,
                                       const ConservationScope& scope = {});

/// One rank of a decomposed run (summary.json "parallel"; solver/shard/parallel/domain.hpp):
/// its particles at the end and its messages over the run. Times are wall time inside the
/// exchanges, waiting for slower ranks included.
struct RankTraffic {
  double owned = 0, halo_rows = 0, halo_sent = 0, rebalances = 0;
  double halo_bytes = 0, halo_seconds = 0;           // state and gradient refreshes
  double rebalance_bytes = 0, rebalance_seconds = 0; // migration and halo choice
  double contact_seconds = 0;                        // the constraint's gathers
  double cost = 0;  // summed particle costs at the last rebalance (parallel/particle_cost.hpp)
};

struct RunSummary {
  std::string status = "completed";
  std::string version;
  std::string title, case_path;
  std::size_t particles = 0;
  int threads = 1;
  int ranks = 1;  // MPI ranks (1: not under mpirun)
  std::int64_t steps = 0, final_step = 0;
  double final_time = 0, end_time = 0;
  double wall_seconds = 0;
  std::size_t frames = 0;
  std::size_t contact_impulses = 0;  // Simulation::contact_impulses (since start or restart)
  GlobalSums initial, final_;
  Geometry geometry = Geometry::planar;  // the units of the sums
  ConservationScope scope;               // which sums the scene conserves
  std::optional<FailureInfo> failure;
  std::vector<RankTraffic> rank_traffic;  // decomposed runs: one per rank, in rank order
};

/// The JSON text (pretty-printed, numbers with %.17g, non-finite numbers as null).
std::string summary_json(const RunSummary& s);
/// Write summary_json(s) to `path` atomically.
void write_summary(const std::filesystem::path& path, const RunSummary& s);

/// JSON string literal for `s` (quotes included).
std::string json_quote(const std::string& s);

}  // namespace shard::output
