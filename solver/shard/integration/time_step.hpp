#pragma once
// Time-step control and the Padé density update (method.md §8).
#include <cstddef>

#include "shard/particles/particle_store.hpp"

namespace shard {

struct Rates;

/// What set a step: the particle whose bound is the smallest and which bound it was.
struct StepVote {
  enum class Bound { cfl, acceleration };
  double dt = 0;
  std::size_t particle = 0;  // owned row of the limiting particle (the first attaining dt)
  Bound bound = Bound::cfl;
};

/// Δt = C_cfl min_i h/(c_L,i + |v_i|), and Δt <= 0.25 sqrt(h/|a_i|) (method.md §8), over the
/// owned particles; without accelerations (empty rates) the CFL bound alone.
StepVote stable_time_step(const ParticleStore& s, const Rates& r, double h, double cfl);

/// Padé density step ρ_new = ρ (2 − ε)/(2 + ε), ε = −Δt (dρ/dt)/ρ, which keeps ρ > 0 for
/// any compression rate (method.md §8).
/// For doubles and SIMD packs alike (simd/pack.hpp).
template <class T>
inline T pade_density(T rho, T eps) {
  return rho * (T(2.0) - eps) / (T(2.0) + eps);
}

}  // namespace shard
