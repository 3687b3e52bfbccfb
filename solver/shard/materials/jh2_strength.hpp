#pragma once
// Johnson–Holmquist JH-2 strength and damage for brittle materials (method.md §7, the
// paper's Table 1 made exact). Two solutions of steps 5–15 (interface.md numerics.jh2_update):
//
// explicit_lagged — Table 1 as written: step 5 uses the post-return σ_e of the two previous
//   steps, (σ_eⁿ − σ_eⁿ⁻¹)/(3G); steps 6, 8, 9 (and the ΔU of step 13) use Pⁿ.
//
// iterative — steps 5–15 solved consistently within the step: step 5 uses σ_e^{n+1} − σ_eⁿ
//   and steps 6, 8, 9, 13 use P^{n+1}. Procedure:
//   (a) Elastic predictor p_tr = P(ρ^{n+1}, ΔPⁿ, Dⁿ) (step 15 with no new bulking).
//       If P*(p_tr) + T* ≤ 0 the point fails at once (step 6): D = 1.
//   (b) Loading test against the current surface σ_i − Dⁿ(σ_i − σ_f) evaluated at p_tr
//       [choice]. Inside: the step is elastic (Δε_p = 0, D = Dⁿ, P = p_tr), which satisfies
//       steps 5–15 exactly. The test is made at the predictor, not at the iterated P^{n+1},
//       because for a material whose softening is steeper than elastic unloading (below) the
//       bulking pressure of a failing point raises the intact surface above the trial, which
//       would switch the damage off again: with the test at P^{n+1} the discrete system has
//       no solution at the onset of failure.
//   (c) Loading: find D^{n+1} ∈ [Dⁿ, 1] with h(D) = min(1, Dⁿ + Δε_p(D)/ε_p^f) − D = 0,
//       where for each D the pressure p(D) solves p = P(ρ^{n+1}, ΔP(ΔU(D, p)), D) (steps
//       13–15 with σ_i, σ_f at p) by a secant-accelerated fixed-point iteration, and
//       Δε_p(D) = max(0, Δt ε̇ − (σ_e^{n+1}(D, p) − σ_eⁿ)/(3G)). h(Dⁿ) > 0 on loading and
//       h(1) ≤ 0, and h is continuous, so the bracketed Illinois (regula falsi) iteration
//       always has a root to find. Tolerances: |h| ≤ 1e-10 max(D, 1e-6) and pressure
//       residual ≤ 1e-10 max(|p|, 1e-6 P_HEL); at most kMaxOuter × kMaxInner evaluations,
//       else std::runtime_error.
//
// D1 = 0 (Johnson & Holmquist 1994, their first damage case) means ε_p^f = 0: a point fails
// completely in the step it deforms plastically (Δε_p > 0), as the limit D1 → 0 of step 7;
// without plastic strain it keeps its damage. B = 0 means no fractured strength (σ_f = 0).
//
// Damage-rate limit (optional, material key damage_rate_limit, Ḋ_max in 1/s; absent = the
// paper's algorithm): D^{n+1} ≤ Dⁿ + Ḋ_max Δt after step 7 (explicit) or inside the consistent
// solve of step 7 (iterative), for every way damage grows — plastic strain, tension
// (P* + T* ≤ 0) and D1 = 0. A point then needs at least 1/Ḋ_max to fail, whatever the step.
// It is the "delay damage" of Allix & Deü (Engrg. Trans. 45 (1997) 29–46), Ḋ ≤ 1/τ_c, whose
// bounded rate gives local softening damage a time scale and, with the wave speed, a length
// c τ_c; and it is the scale of the crack-growth limit of the Grady–Kipp damage in SPH codes
// (Benz & Asphaug, Comput. Phys. Commun. 87 (1995) 253–265: dD^{1/3}/dt ≤ c_g/R_s, crack speed
// c_g = 0.4 c_L over the particle's size R_s; Spheral, miluphcuda), with Ḋ_max = c_crack/ℓ
// for a crack speed and a fixed material length ℓ (not the particle size). Where the
// departure from the paper's Table 1 matters: only where the unlimited update would damage a
// point faster than Ḋ_max; the surfaces (steps 8–10) follow the limited D, so stress can stay
// above the damaged strength for up to 1/Ḋ_max (the delay); and a point failing in tension
// keeps failing while it sits on its tensile floor −T (1 − D) (on_tensile_floor).
//
// Nonlocal damage (optional, material key damage_length ℓ in m; absent = the paper's local
// update; docs/method.md §7 "Nonlocal damage"). The driver of step 7, the plastic strain
// increment, is averaged over a material length: each update reports the point's plastic
// strain rate q = Δε_p/Δt of step 5 (its damage driver); the caller averages q over the
// body's points within ℓ (interaction/nonlocal_average.hpp, a weight that does not depend on
// Δ) and passes the average q̄ of the last committed step; step 7 then takes Δt q̄ in place of
// the point's own Δε_p, with the point's own ε_p^f: D^{n+1} = min(1, Dⁿ + Δt q̄/ε_p^f) (D1 = 0:
// D = 1 once q̄ > 0). Tension (step 6, P* + T* ≤ 0) stays local, as in the paper. The average
// is of the previous step's rates (lagged one step, as step 5 lags σ_e), so one pass per step
// suffices. It is the nonlocal integral damage of Pijaudier-Cabot & Bažant (J. Eng. Mech. 113
// (1987) 1512–1533) with the plastic strain as the nonlocal variable: softening then
// localises over ℓ, not over one spacing.
//
// Snap-back. On the damage surface, with P fixed, step 5 + 7 + 10 give
//   ΔD (1 − r) = Δt ε̇/ε_p^f (+ terms from dσ_i, dσ_f),   r = (σ_i − σ_f)/(3G ε_p^f).
// For r < 1 (the glass sets, r ≈ 0.75–1.0) damage grows at a finite rate. For r > 1
// (B4C: σ_i − σ_f ≈ 11.5 GPa, 3G = 591 GPa, ε_p^f ≈ 0.001, r ≈ 19) there is no continuous
// solution: the consistent update fails the point completely in the step the surface is
// reached, and the explicit update does the same within a few steps (its ΔD grows by a
// factor ≈ 1 + r per step), so the two agree to O(Δt) in strain.
#include <algorithm>

#include "shard/core/types.hpp"
#include "shard/materials/eos.hpp"
#include "shard/materials/material_params.hpp"
#include "shard/materials/point_state.hpp"

namespace shard {

/// The JH-2 surfaces at one pressure and strain rate, absolute units (Pa).
struct Jh2Surfaces {
  double sigma_i = 0;  // intact strength σ_i = σ_HEL A (P* + T*)^N (1 + C ln ε̇*) (step 8)
  double sigma_f = 0;  // fractured strength σ_HEL min(B P*^M (1 + C ln ε̇*), σ*_fmax) (step 9)
  double eps_f = 0;    // plastic strain to failure ε_p^f = D1 (P* + T*)^D2 (step 6)
  bool fails = false;  // P* + T* ≤ 0: the material fails at once (step 6)
  /// Current surface σ_i − D (σ_i − σ_f) (step 10).
  double at(double D) const { return sigma_i - D * (sigma_i - sigma_f); }
};

/// Outcome of one JH-2 update, before the Jaumann rotation.
struct Jh2Result {
  Deviator S;         // returned deviator (step 11)
  double P = 0;       // pressure (step 15)
  double D = 0;       // damage D^{n+1}
  double dP = 0;      // bulking pressure ΔP^{n+1} (step 14)
  double deps_p = 0;  // Δε_p of step 5
  double sig_e = 0;   // post-return σ_e^{n+1}
  int iterations = 0; // outer iterations of the iterative solve (0 for explicit)
  double driver = 0;  // plastic strain rate Δε_p/Δt of step 5, 1/s (nonlocal damage's driver)
};

class Jh2Strength {
 public:
  static constexpr int kMaxOuter = 100;
  static constexpr int kMaxInner = 100;

  /// Throws std::invalid_argument if G, P_HEL, σ_HEL (given or derived as 1.5 (HEL − P_HEL))
  /// or ε̇0 is not positive. `bulking` enables steps 13–14 (only meaningful with the JH-2
  /// polynomial EOS, whose K1 is the bulking modulus; with another EOS ΔP stays 0).
  Jh2Strength(const MaterialParams& params, bool bulking);

  /// 1 + C ln ε̇*, with ln ε̇* taken as 0 for ε̇* < 1 (method.md §7 step 4 [lit]).
  double rate_factor(double eps_rate) const;
  /// Surfaces at pressure P for a given rate factor (steps 6, 8, 9), every pow() guarded.
  Jh2Surfaces surfaces(double P, double rate_factor) const;
  /// The three surfaces one by one (0 where P* + T* ≤ 0, resp. P* ≤ 0): σ_i (step 8), σ_f
  /// (step 9), ε_p^f (step 6). The explicit update asks only for those a point needs.
  double intact_strength(double P, double rate_factor) const;
  double fractured_strength(double P, double rate_factor) const;
  double failure_strain(double P) const;
  /// Elastic energy density U(D) = [σ_i − D (σ_i − σ_f)]²/(6G) (step 13, absolute units).
  double elastic_energy(const Jh2Surfaces& s, double D) const;
  /// Step 14: ΔP^{n+1} = −K1 μ + √((K1 μ + ΔPⁿ)² + 2 β K1 ΔU) for ΔU > 0, else ΔPⁿ;
  /// evaluated in a cancellation-free form. Never below ΔPⁿ.
  double bulking_pressure(double dP_old, double mu, double dU) const;
  /// Step 7: D after a plastic strain increment Δε_p from Dⁿ, before the rate limit:
  /// min(1, Dⁿ + Δε_p/ε_p^f); ε_p^f = 0 (D1 = 0) fails at once if Δε_p > 0; tension (fails) too.
  double damage(const Jh2Surfaces& s, double D_old, double deps) const;
  /// The damage-rate limit on D^{n+1} over a step dt (none if damage_rate_limit is 0).
  double rate_limited(double D, double D_old, double dt) const {
    return rate_limit_ > 0.0 ? std::min(D, D_old + rate_limit_ * dt) : D;
  }
  /// With the damage-rate limit, a partly damaged point held at its tensile floor −T (1 − D)
  /// goes on failing in tension: the generalisation of step 6's P* + T* ≤ 0 (the same test at
  /// D = 0) that a tensile failure spread over several steps needs, since the floor rises as D
  /// grows. Without the limit step 6 is as in the paper (D = 1 at once, the question does not
  /// arise).
  bool on_tensile_floor(double P, double D) const {
    return rate_limit_ > 0.0 && D > 0.0 && D < 1.0 && P <= tensile_floor(D);
  }
  /// Tensile limit −T (1 − D) (step 15 [lit]).
  double tensile_floor(double D) const { return -T_ * (1.0 - D); }
  /// Step 15 pressure from the EOS with the given ΔP and D, floored at −T (1 − D).
  double pressure(const EosModel& eos, double rho, double e, double dP, double D) const;

  double sigma_HEL() const { return sigma_HEL_; }
  double P_HEL() const { return P_HEL_; }

  /// One update from the committed state `old` (method.md §7 steps 3–11, 13–15) given the
  /// elastic trial Ŝ (steps 1–2), the equivalent strain rate ε̇ (step 4), and ρ^{n+1},
  /// e^{n+1}. `nonlocal_driver` (nonlocal damage only; null otherwise) points to the averaged
  /// plastic strain rate q̄, 1/s, whose Δt q̄ replaces the point's Δε_p in step 7. Throws std::runtime_error
  /// if the iterative solve does not converge.
  Jh2Result update(const PointState& old, const Deviator& trial, double eps_rate, double dt,
                   double rho, double e, const EosModel& eos, Jh2Update mode,
                   const double* nonlocal_driver = nullptr) const;
  /// D^{n+1} from the averaged plastic strain rate q̄ (steps 6–7 with Δt q̄, rate-limited).
  double nonlocal_damage(const Jh2Surfaces& s, double D_old, double q_bar, double dt) const;

 private:
  friend class Jh2ElasticPack;  // the same update on SIMD packs (jh2_elastic_pack.hpp)

  Jh2Result update_explicit(const PointState& old, const Deviator& trial, double sig_trial,
                            double eps_rate, double dt, double rho, double e,
                            const EosModel& eos, const double* q_bar) const;
  Jh2Result update_iterative(const PointState& old, const Deviator& trial, double sig_trial,
                             double eps_rate, double dt, double rho, double e,
                             const EosModel& eos, const double* q_bar) const;
  /// Steps 10, 11, 13, 14, 15 for a chosen D^{n+1} and the surfaces `s` of that step.
  Jh2Result finish(const PointState& old, const Deviator& trial, double sig_trial,
                   const Jh2Surfaces& s, double D, double rho, double e,
                   const EosModel& eos) const;

  double G_, P_HEL_, sigma_HEL_, Tstar_, T_;
  double A_, N_, C_, B_, M_, sfmax_, D1_, D2_, eps0_;
  double K1_, beta_, rho0_;
  double rate_limit_;  // Ḋ_max, 1/s; 0 = off
  bool bulking_;
};

}  // namespace shard
