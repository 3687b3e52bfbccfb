#pragma once
// The interaction driver: from the current (stage) state and the pair list, the rates of
// density, velocity, energy and the velocity gradient of every owned particle
// (method.md §3 pair sums, §4 axisymmetric source terms). Thin: the physics of a pair is
// contact_pair() in pair_interaction.hpp; this file owns threads and accumulation.
#include <vector>

#include "shard/boundaries/ghosts.hpp"
#include "shard/interaction/pair_vector.hpp"
#include "shard/interaction/artificial_stress.hpp"
#include "shard/interaction/packed_particle.hpp"
#include "shard/interaction/particle_view.hpp"
#include "shard/kernels/kernel.hpp"
#include "shard/particles/cell_list.hpp"
#include "shard/particles/particle_store.hpp"
#include "shard/scene/case.hpp"

namespace shard {

/// Rates of the owned particles, SoA.
///
/// The energy rate is kept in its conservative parts (method.md §3):
///   de/dt = power − a_pair·v + de_hoop,  power = (2/ρ) Σ_j V_j |W'| T*·v*,
/// because Σ_i m_i power_i = 0 exactly (each contact's power enters both sides with
/// opposite signs). The integrator evaluates a_pair·v with the mean of the old and new
/// velocities, so Σ m (e + v²/2) is conserved to round-off by the time stepping as well.
struct Rates {
  std::vector<double> drho;           // dρ/dt
  std::vector<double> ax, ay;         // dv/dt from the pair sums
  std::vector<double> hx, hy;         // dv/dt from the hoop terms (axisymmetric only)
  std::vector<double> power;          // contact power per unit mass (pair sums)
  std::vector<double> de_hoop;        // hoop work per unit mass (axisymmetric only)
  std::vector<double> Lxx, Lxy, Lyx, Lyy;  // L_ab = ∂v_a/∂x_b: contact velocities, or the corrected gradient (deviator_rate)
  std::vector<double> Lzz;            // v_y / y (axisymmetric), 0 planar
  void resize(std::size_t n, bool axisymmetric);
  /// Total acceleration of particle k.
  Vec2 acceleration(std::size_t k) const {
    return hx.empty() ? Vec2(ax[k], ay[k]) : Vec2(ax[k] + hx[k], ay[k] + hy[k]);
  }
  /// de/dt of particle k for the velocity v_mean at which the pair forces do their work.
  double energy_rate(std::size_t k, const Vec2& v_mean) const {
    const double e = power[k] - (ax[k] * v_mean.x() + ay[k] * v_mean.y());
    return de_hoop.empty() ? e : e + de_hoop[k];
  }
  /// Rate of deformation and spin of particle k (method.md §6).
  StrainRate strain_rate(std::size_t k) const {
    StrainRate d;
    d.xx = Lxx[k];
    d.yy = Lyy[k];
    d.xy = 0.5 * (Lxy[k] + Lyx[k]);
    d.zz = Lzz[k];
    d.spin = 0.5 * (Lxy[k] - Lyx[k]);
    return d;
  }
};

struct InteractionOptions {
  Geometry geometry = Geometry::planar;
  Reconstruction reconstruction = Reconstruction::muscl;
  Limiter limiter = Limiter::minmod;
  double artificial_stress = 0.0;  // Gray–Monaghan ε (0 = off)
  double spacing = 0.0;            // Δ, for the artificial-stress ratio W(r)/W(Δ)
  DeviatorRate deviator_rate = DeviatorRate::gradient;  // case.hpp
};

/// The interaction options a case asks for (one place, for the solver and the tests).
inline InteractionOptions interaction_options(const Case& c) {
  return {c.scene.geometry, c.numerics.reconstruction, c.numerics.limiter,
          c.numerics.artificial_stress, c.scene.spacing, c.numerics.deviator_rate};
}

class InteractionDriver {
 public:
  InteractionDriver(const InteractionOptions& opt, const Kernel& kernel)
      : opt_(opt), kernel_(kernel) {}

  /// Evaluate all rates of the owned particles at the store's current state. Ghosts must be
  /// refreshed. Deterministic for a given thread count.
  void compute(const ParticleStore& s, const PairList& pairs, const Boundaries& b, Rates& out);

  /// Gradients of the last compute() (owned and ghost), for tests and diagnostics.
  const std::vector<FieldGradients>& gradients() const { return grad_; }
  const Kernel& kernel() const { return kernel_; }

  /// Kernel-gradient-corrected gradients (method.md §3): ∇q_i = L_i^c Σ_j V_j (q_j − q_i) ∇_i W,
  /// L_i^c = [Σ_j V_j ∇_i W ⊗ x_ij]⁻¹, over neighbours of the same body. Where the
  /// correction matrix is near singular (a particle with too few neighbours) the gradient
  /// is zero, i.e. that particle falls back to first order.
  /// with_stress = false: velocity gradients only (the stress gradients are left zero).
  void compute_gradients(const ParticleStore& s, const PairList& pairs, const Boundaries& b,
                         bool with_stress);
  template <int F>
  void gradient_pass(const ParticleStore& s, const PairList& pairs, const Boundaries& b);

 private:
  template <class Recon>
  void pair_pass(const ParticleStore& s, const PairList& pairs, Rates& out);
  void source_terms(const ParticleStore& s, Rates& out) const;
  /// Replace L of the owned particles by their corrected velocity gradient (deviator_rate).
  void use_gradient_for_deviator(const ParticleStore& s, Rates& out) const;

  InteractionOptions opt_;
  Kernel kernel_;
  std::vector<PackedParticle> packed_;
  std::vector<GhostFrame> ghost_frames_;  // per ghost (pair_vector.hpp)
  std::vector<ArtificialStress> art_;  // per particle, only when ε > 0
  std::vector<FieldGradients> grad_;
  std::vector<unsigned char> grad_valid_;  // owned: the correction matrix was invertible
  std::vector<std::vector<double>> thread_acc_;  // per-thread accumulators, reused
};

}  // namespace shard
