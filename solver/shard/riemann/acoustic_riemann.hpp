#pragma once
// Acoustic (linearised) Riemann solver for a solid contact: a normal (longitudinal) and a
// shear problem, each with the two sides' own impedances (method.md §3). Side `l` is the
// left particle of the pair, side `r` the right one; n points from l to r. Branch-free, on
// any number type R (double, or a SIMD pack with one pair per lane).
#include "shard/riemann/contact_state.hpp"
#include "shard/simd/pack.hpp"

namespace shard {

struct AcousticRiemann {
  /// Exact solution of the linear acoustic problem:
  ///   u*  = (Z_l u_l + Z_r u_r + σn_r − σn_l) / (Z_l + Z_r)
  ///   σn* = (Z_r σn_l + Z_l σn_r + Z_l Z_r (u_r − u_l)) / (Z_l + Z_r)
  /// and the same with the shear impedances for (w*, τ*). With no shear stiffness on
  /// either side (Zs_l + Zs_r = 0, fluids) τ* = 0 and w* is the mean.
  template <class R>
  SHARD_INLINE static ContactSolutionT<R> solve(const ContactStateT<R>& l, const ContactStateT<R>& r) {
    using simd::select;
    ContactSolutionT<R> s;
    // Grouped so that swapping the sides (u, w → −u, −w; σn, τ unchanged; n → −n) gives
    // exactly −u*, −w* and the same σn*, τ*: the two sides' terms are added before the
    // stress difference (pair_kernel.hpp, one orientation for every pair).
    const R inv_z = R(1.0) / (l.Z + r.Z);
    s.u = (l.Z * l.u + r.Z * r.u + (r.sn - l.sn)) * inv_z;
    // Z_l Z_r (u_r − u_l) is symmetric itself, so it may be fused onto the symmetric sum.
    s.sn = simd::fma(l.Z * r.Z, r.u - l.u, r.Z * l.sn + l.Z * r.sn) * inv_z;
    const R zs = l.Zs + r.Zs;
    const auto shear = zs > R(0.0);
    const R inv_zs = R(1.0) / select(shear, zs, R(1.0));
    s.w = select(shear, (l.Zs * l.w + r.Zs * r.w + (r.tau - l.tau)) * inv_zs, R(0.5) * (l.w + r.w));
    s.tau = select(shear, simd::fma(l.Zs * r.Zs, r.w - l.w, r.Zs * l.tau + l.Zs * r.tau) * inv_zs, R(0.0));
    return s;
  }

  /// Contact velocity of one side against a traction-free contact, from that side's
  /// characteristic: σ* − σ_l = Z_l (u* − u_l) for the left side and
  /// σ* − σ_r = −Z_r (u* − u_r) for the right (method.md §5, no-tension contacts).
  template <class R>
  SHARD_INLINE static R free_velocity_left(R u, R sn, R Z) { return u - sn / Z; }
  template <class R>
  SHARD_INLINE static R free_velocity_right(R u, R sn, R Z) { return u + sn / Z; }
};

}  // namespace shard
