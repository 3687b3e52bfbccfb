#pragma once
// A particle's share of a step's work, for balancing the ranks by cost (domain.hpp,
// Balance::cost): the neighbours listed for it (the gradient pass reads every listed slot,
// the pair pass those within the support, the list build writes them) plus the work done
// once per particle (state packing, the two constitutive updates, the step-size and health
// checks), expressed in listed slots.
//
// kParticleSlots from the glass step's measured phases (docs/performance.md, 1 thread): the
// per-slot phases (pair pass 44 %, gradient pass 23 %, lists 6.5 %) take 73.5 % of the step,
// the per-particle ones (JH-2 update 17 %, packing 4 %, the rest 6 %) 27 %, at 36 listed slots
// per particle: 36 × 27 / 73.5 = 13.2 slots. An integer, so the bisection's sums are exact
// (decomposition.hpp) and the split does not depend on the order ranks add them.
#include <cstdint>

namespace shard::parallel {

inline constexpr std::int64_t kParticleSlots = 13;

inline std::int64_t particle_cost(std::int32_t listed) { return std::int64_t{listed} + kParticleSlots; }

}  // namespace shard::parallel
