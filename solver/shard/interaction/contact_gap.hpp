#pragma once
// Inter-body non-penetration (our choice; README "Method choices"). The acoustic Riemann
// contact decelerates a head-on pair over its own acoustic time Δ/c, during which it closes
// by about (relative speed / c) Δ: from an impact speed near the bulk sound speed the first
// particles of two bodies pass through each other (glass on glass from ~4 km/s). Within a
// body the jump is spread over several particles and this does not happen.
//
// The constraint: after each step, a pair of particles of *different bodies* that is closer
// than `fraction` × the touching distance of their cells and still approaching collides
// perfectly inelastically along its line of centres — equal and opposite impulses remove the
// normal relative velocity, and the kinetic energy lost, ½ μ w² (μ the reduced mass, w the
// normal approach speed), becomes internal energy of the two (the same specific amount each).
// Momentum, angular momentum about the pair and total energy are conserved exactly; the
// tangential (sliding) motion is untouched. Cells: a particle of in-plane area A has width
// w = min(Δ, A/Δ) along its compression (uniaxial compression keeps the lateral width Δ), and
// two cells touch at (w_i + w_j)/2.
//
// Rigid walls get the same constraint with the particle's mirror image as the other side: a
// wall is a contact with the mirrored body (method.md "Boundaries and interfaces"), so a
// particle closer to the wall than `fraction` × half its cell width (its image then closer
// than `fraction` × the touching distance) and approaching the wall loses its normal velocity
// relative to the wall, and the kinetic energy lost, ½ w² per unit mass, becomes its internal
// energy. Without it one body on a free-slip wall would not reproduce the symmetric collision
// of two bodies, which do get the constraint; and a slow particle pressed onto a wall feels a
// repulsion that vanishes with the distance (the kernel gradient does at r = 0), so it can
// creep through (failed, expanded glass at ~10 m/s did).
#include <cstddef>
#include <vector>

#include "shard/boundaries/wall.hpp"

#include "shard/particles/neighbour_list.hpp"
#include "shard/particles/particle_store.hpp"

namespace shard {

struct ContactGap {
  double fraction = 0.0;     // of the touching distance; 0 = off
  double spacing = 0.0;      // Δ, m
  bool axisymmetric = false; // ring masses: A = m / (2π y ρ)
};

/// Apply the constraint to the owned particles of `s` over the pairs of the neighbour lists
/// (which hold every pair closer than the constraint distance; rows past n_owned — halo
/// copies, images — are skipped). Each pair is taken once, from its lower-key particle, in
/// particle order and then key order, one after the other, so the result does not depend on
/// the thread count. Returns the number of impulses applied.
std::size_t enforce_contact_gap(ParticleStore& s, const NeighbourList& list, const ContactGap& gap);

/// The pair (i, j) of different bodies is closer than the constraint distance (positions and
/// cell widths only: the constraint does not change them, so this holds for a whole sweep).
bool contact_gap_candidate(const ParticleStore& s, std::size_t i, std::size_t j, const ContactGap& gap);
/// The impulse of one candidate pair, if it is approaching; returns whether it applied one.
/// enforce_contact_gap is these two in its order; a decomposed run sweeps the same pairs in
/// the same order (parallel/contact_gap_ranks.hpp).
bool contact_gap_impulse(ParticleStore& s, std::size_t i, std::size_t j, const ContactGap& gap);

/// Apply the wall constraint to the owned particles of `s` against the walls at time `time`
/// (each wall at its point + time × velocity). Per particle, so any split gives the same
/// result. Returns the number of impulses applied.
std::size_t enforce_wall_gap(ParticleStore& s, const std::vector<WallSpec>& walls, double time,
                             const ContactGap& gap);

}  // namespace shard
