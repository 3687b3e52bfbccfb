#pragma once
// The rates of the owned particles (method.md §3 pair sums, §4 axisymmetric source terms)
// and the interaction driver that computes them from the pair inputs of a stage. Thin: the
// physics of a pair is in pair_kernel.hpp; the passes (gradient_pass.cpp, pair_pass.cpp)
// loop over the neighbour lists, gather and accumulate.
#include <vector>

#include "shard/core/types.hpp"
#include "shard/interaction/options.hpp"
#include "shard/interaction/pair_inputs.hpp"
#include "shard/kernels/kernel.hpp"
#include "shard/particles/neighbour_list.hpp"
#include "shard/particles/particle_store.hpp"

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

/// Which vector width the passes use: the build's widest SIMD packs, or one pair at a time
/// (the scalar reference; same sums, bit for bit, tests/numerics/test_pair_passes.cpp).
enum class PassWidth { simd, scalar };

class InteractionDriver {
 public:
  InteractionDriver(const InteractionOptions& opt, const Kernel& kernel,
                    PassWidth width = PassWidth::simd)
      : opt_(opt), kernel_(kernel), width_(width) {}

  const InteractionOptions& options() const { return opt_; }
  const Kernel& kernel() const { return kernel_; }

  /// Whether this stage needs the gradient pass, and with the stress gradients: MUSCL
  /// always; first order only for the deviator's velocity gradient (deviator_rate).
  bool needs_gradients(bool has_deviator) const;
  bool needs_stress_gradients() const { return opt_.reconstruction == Reconstruction::muscl; }

  /// Kernel-gradient-corrected gradients (method.md §3) of the owned rows:
  /// ∇q_i = L_i^c Σ_j V_j (q_j − q_i) ∇_i W, L_i^c = [Σ_j V_j ∇_i W ⊗ x_ij]⁻¹, over
  /// neighbours of the same body and its symmetry images (partner_gradients adds the contact
  /// partners of one material). Where the correction matrix is near
  /// singular (a particle with too few neighbours) the gradient is zero, i.e. that particle
  /// falls back to first order. Writes t.grad and t.grad_valid for rows [0, n_owned); images
  /// and halo rows get theirs afterwards (images.hpp, the halo exchange). Also writes the
  /// list's entries within the support to `active`, for the pair pass.
  void gradients(PairInputs& t, const NeighbourList& nl, ActiveNeighbours& active) const;

  /// Whether the gradients take in contact partners of one material (InteractionOptions::
  /// body_material): then every stage runs the partner pass, on every rank alike.
  bool has_partner_pass() const;

  /// The partner pass (gradient_pass.cpp), after gradients() and after the halo rows and
  /// images have their gradients: the owned rows with a sliding neighbour get their gradients
  /// again over their contact partners of one material too, each partner's velocity less the
  /// slip. Returns has_partner_pass(): the halo rows and images must then take the owned
  /// rows' gradients again.
  bool partner_gradients(PairInputs& t, const NeighbourList& nl) const;

  /// The rates of the owned particles: the pair pass over `pairs` (the neighbour lists, or
  /// their active entries after a gradient pass), the corrected velocity gradient for the
  /// deviator (deviator_rate), and the axisymmetric hoop terms. The pair inputs must be
  /// complete (images, artificial stress, gradients).
  void rates(const ParticleStore& s, const PairInputs& t, const NeighbourView& pairs, Rates& out) const;

 private:
  void pair_pass(const ParticleStore& s, const PairInputs& t, const NeighbourView& nl, Rates& out) const;
  void source_terms(const ParticleStore& s, Rates& out) const;

  InteractionOptions opt_;
  Kernel kernel_;
  PassWidth width_;
};

}  // namespace shard
