#pragma once
// The explicit JH-2 update (jh2_strength.hpp, Table 1 as written) of W points at once on SIMD
// packs, for the case most points of a brittle body are in at most steps: intact (Dⁿ = 0),
// not in tension beyond T (P*ⁿ + T* > 0), and a trial deviator inside the intact surface. Then
// the step is elastic (docs/method.md §7): steps 1–4 and 8 give Ŝ and σ_i, step 11 keeps Ŝ,
// D and ΔP do not change, step 15 gives P from the JH-2 polynomial, and step 12 rotates Ŝ.
// The lanes that are not in that case come back unset in a mask, for Material::update.
//
// Every formula here is the scalar one's, operation for operation and in the same order
// (Jh2Strength::update_explicit and finish, Jh2PolynomialEos, elastic_trial, jaumann_rotate,
// Material::longitudinal_speed and shear_speed), with std::max(a, b) as a < b ? b : a: the
// project compiles with -ffp-contract=off and the packs have IEEE semantics (simd/pack.hpp),
// so a lane holds the bits Material::update gives (tests/materials/test_jh2_elastic_pack.cpp).
// pow, log, cos and sin are the scalar library's, lane by lane, where a lane needs them.
#include <cmath>

#include "shard/materials/eos.hpp"
#include "shard/materials/jh2_strength.hpp"
#include "shard/simd/pack.hpp"

namespace shard {

/// W points of one JH-2 body, lane l = point l: read as the committed state, written as the
/// new one where the step is elastic (Jh2ElasticPack::step).
template <int W>
struct Jh2Lanes {
  using R = simd::Pack<W>;
  R sxx, syy, sxy, szz;  // deviator: Sⁿ in, S^{n+1} out (after the Jaumann rotation)
  R P;                   // pressure: Pⁿ in, P^{n+1} out
  R D, dP;               // damage and bulking pressure: read (an elastic step keeps both)
  R sig_e;               // post-return σ_e: σ_eⁿ in, σ_e^{n+1} out
};

/// Rate of deformation and spin of W points (StrainRate by lanes).
template <int W>
struct StrainRateLanes {
  simd::Pack<W> xx, yy, xy, zz, spin;
};

/// The elastic JH-2 step and the sound speeds of one material with the JH-2 strength and the
/// JH-2 polynomial EOS, on packs.
class Jh2ElasticPack {
 public:
  Jh2ElasticPack(const Jh2Strength& s, const Jh2PolynomialEos& eos)
      : G_(s.G_), P_HEL_(s.P_HEL_), Tstar_(s.Tstar_), T_(s.T_), sHEL_A_(s.sigma_HEL_ * s.A_),
        N_(s.N_), C_(s.C_), eps0_(s.eps0_), bulking_(s.bulking_), eos_(eos) {}

  /// Steps 1–4, 8, 10–12 and 15 of the explicit update over dt at the new density rho (the
  /// JH-2 polynomial does not depend on the energy), for every lane of `x`; returns the lanes where that is the whole update (the
  /// elastic case above). For those lanes Material::update also sets σ_eⁿ⁻¹ ← σ_eⁿ, ε_p ←
  /// ε_p + 0, the damage driver to 0, and keeps D, ΔP and the temperature; the other lanes of
  /// `x` hold no meaningful values.
  template <int W>
  simd::Mask<W> step(Jh2Lanes<W>& x, const StrainRateLanes<W>& d, double dt,
                     simd::Pack<W> rho) const;

  /// c_L and c_S at density rho (Material::longitudinal_speed, shear_speed; this EOS's
  /// bulk modulus does not depend on e).
  template <int W>
  void speeds(simd::Pack<W> rho, simd::Pack<W>& cL, simd::Pack<W>& cS) const;

 private:
  template <int W>
  static simd::Pack<W> std_max(simd::Pack<W> a, simd::Pack<W> b) {
    return simd::select(a < b, b, a);  // std::max's rule (NaN and signed zeros as it does)
  }
  /// fn applied lane by lane where `m` is set, `fill` elsewhere.
  template <int W, class F>
  static simd::Pack<W> per_lane(simd::Mask<W> m, simd::Pack<W> a, double fill, F&& fn) {
    alignas(64) double t[W];
    a.store(t);
    const int bits = m.bits();
    for (int l = 0; l < W; ++l) t[l] = (bits >> l & 1) ? fn(t[l]) : fill;
    return simd::Pack<W>::load(t);
  }

  double G_, P_HEL_, Tstar_, T_, sHEL_A_, N_, C_, eps0_;
  bool bulking_;
  Jh2PolynomialEos eos_;
};

template <int W>
simd::Mask<W> Jh2ElasticPack::step(Jh2Lanes<W>& x, const StrainRateLanes<W>& d, double dt,
                                   simd::Pack<W> rho) const {
  using R = simd::Pack<W>;
  // Steps 1–2, elastic_trial: Ŝ = traceless(Sⁿ + 2G Δt dev(d)).
  const R m = (d.xx + d.yy + d.zz) / R(3.0);
  const R exx = d.xx - m, eyy = d.yy - m, exy = d.xy, ezz = d.zz - m;
  const R f = R(2.0 * G_ * dt);
  const R txx = x.sxx + f * exx, tyy = x.syy + f * eyy, txy = x.sxy + f * exy,
          tzz = x.szz + f * ezz;
  const R m2 = (txx + tyy + tzz) / R(3.0);
  const R sxx = txx - m2, syy = tyy - m2, sxy = txy, szz = tzz - m2;
  // Steps 3–4: σ_e of the trial, ε̇ = √(2/3 ė:ė) (contract in deviator.hpp).
  const R sig_trial = simd::sqrt(R(1.5) * (sxx * sxx + syy * syy + szz * szz + R(2.0) * sxy * sxy));
  const R eps_rate =
      simd::sqrt(R(2.0 / 3.0) * (exx * exx + eyy * eyy + ezz * ezz + R(2.0) * exy * exy));
  const R r = eps_rate / R(eps0_);
  const R rf = R(1.0) + R(C_) * per_lane(r > R(1.0), r, 0.0, [](double v) { return std::log(v); });
  // Step 8 at Pⁿ (intact: Dⁿ = 0); P*ⁿ + T* ≤ 0 fails at once (step 6), not elastic.
  const R pt = x.P / R(P_HEL_) + R(Tstar_);
  const simd::Mask<W> intact = (x.D == R(0.0)) && (pt > R(0.0));
  const double N = N_;
  const R pw = per_lane(intact, pt, 0.0, [N](double v) { return std::pow(v, N); });
  const R sigma_i = simd::select(pt > R(0.0), R(sHEL_A_) * pw * rf, R(0.0));
  // Steps 5, 10, 11: no plastic strain while the trial is inside σ_i − D (σ_i − σ_f) (σ_f is
  // not needed at D = 0), and no return inside max(0, that).
  const R at = sigma_i - x.D * (sigma_i - R(0.0));
  const R target = std_max(R(0.0), at);
  const simd::Mask<W> elastic = intact && !(sig_trial > at) && !(sig_trial > target);
  // Step 15 with ΔPⁿ (step 14 adds nothing without damage), floored by the EOS and by JH-2.
  const R dPx = bulking_ ? x.dP : R(0.0);
  const R mu = rho / R(eos_.rho0) - R(1.0);
  const R compressed = mu * (R(eos_.K1) + mu * (R(eos_.K2) + mu * R(eos_.K3))) + dPx;
  const R stretched = eos_.bulking_in_tension ? R(eos_.K1) * mu + dPx : R(eos_.K1) * mu;
  R P = simd::select(mu > R(0.0), compressed, stretched);
  if (eos_.T > 0.0) P = std_max(P, R(-eos_.T * (1.0 - 0.0)));
  x.P = std_max(P, R(-T_ * (1.0 - 0.0)));
  x.sig_e = sig_trial;
  // Step 12, jaumann_rotate: S ← Q S Qᵀ, θ = ω Δt; no rotation where θ = 0.
  const R theta = d.spin * R(dt);
  const simd::Mask<W> turns = theta != R(0.0);
  if (turns.any()) {
    alignas(64) double t[W], cos_t[W], sin_t[W];
    theta.store(t);
    const int bits = turns.bits();
    for (int l = 0; l < W; ++l) {  // cos and sin of one angle: one sincos call
      cos_t[l] = (bits >> l & 1) ? std::cos(t[l]) : 1.0;
      sin_t[l] = (bits >> l & 1) ? std::sin(t[l]) : 0.0;
    }
    const R c = R::load(cos_t), n = R::load(sin_t);
    const R a = sxx, b = sxy, dd = syy;
    x.sxx = simd::select(turns, c * c * a + R(2.0) * c * n * b + n * n * dd, a);
    x.syy = simd::select(turns, n * n * a - R(2.0) * c * n * b + c * c * dd, dd);
    x.sxy = simd::select(turns, c * n * (dd - a) + (c * c - n * n) * b, b);
  } else {
    x.sxx = sxx;
    x.syy = syy;
    x.sxy = sxy;
  }
  x.szz = szz;
  return elastic;
}

template <int W>
void Jh2ElasticPack::speeds(simd::Pack<W> rho, simd::Pack<W>& cL, simd::Pack<W>& cS) const {
  using R = simd::Pack<W>;
  // Expanded states take the solid's speeds at ρ0 (Material::longitudinal_speed).
  const R rr = simd::select(rho < R(eos_.rho0), R(eos_.rho0), rho);
  // Jh2PolynomialEos::bulk_modulus, floored at kMinBulkFraction K1 (eos_bulk_modulus)
  const R mu = rr / R(eos_.rho0) - R(1.0);
  const R dPdmu = simd::select(mu > R(0.0), R(eos_.K1) + mu * (R(2.0 * eos_.K2) + R(3.0 * eos_.K3) * mu),
                               R(eos_.K1));
  const R K = std_max((R(1.0) + mu) * dPdmu, R(kMinBulkFraction * eos_.K1));
  cL = simd::sqrt((K + R(4.0 / 3.0 * G_)) / rr);
  cS = simd::sqrt(R(G_) / rr);
}

}  // namespace shard
