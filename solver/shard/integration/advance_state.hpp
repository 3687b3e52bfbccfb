#pragma once
// One stage's update of the owned particles (method.md §8): velocity, energy, Padé density and
// the constitutive update, from the committed state and the stage's rates.
#include <vector>

#include "shard/interaction/rates.hpp"
#include "shard/materials/material.hpp"
#include "shard/particles/particle_store.hpp"

namespace shard {

/// Advance the owned particles from the committed state `n` by `dt` with the rates `r`
/// (evaluated at the stage state held in `s`): velocity, energy, Padé density, and the
/// constitutive update on the new state (method.md §8). Positions are set by the caller.
/// `mats` is indexed by body. `q_bar`: the averaged damage drivers of the owned rows (nonlocal
/// damage), or null. With `width` simd, rows of one JH-2 body whose step is elastic are
/// updated W at a time on SIMD packs (jh2_elastic_pack.hpp); scalar updates one row at a time
/// (the reference; the same bits, tests/numerics/test_advance_state.cpp). Rethrows the first
/// failure of a constitutive update (an unconverged JH-2 solve, an EOS out of range).
void advance_state(ParticleStore& s, const ParticleStore& n, const Rates& r, double dt,
                   const std::vector<Material>& mats, Jh2Update mode,
                   const std::vector<double>* q_bar, PassWidth width = PassWidth::simd);

}  // namespace shard
