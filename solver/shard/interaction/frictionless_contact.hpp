#pragma once
// The frictionless, tension-free contact (ContactRule::sliding: two bodies, or a body and a
// free-slip wall), posed in the frame of the interface rather than of the pair (method.md §5).
// Pure functions on numbers or SIMD packs, for pair_kernel.hpp's contact_pair.
//
// Why not the pair frame. A frictionless interface of unit normal N and tangent T = (−N_y, N_x)
// carries no shear *on the interface*, σ_NT = 0, and its two sides may slip along T. For an
// oblique pair (n ≠ ±N) the pair-frame shear τ = t·σ·n is not that: in interface components
//     τ = n_N n_T (σ_TT − σ_NN) + (n_N² − n_T²) σ_NT,      n_N = n·N, n_T = n·T,
// so in a plane wave along a wall (σ_TT ≠ σ_NN, σ_NT = 0) τ ≠ 0 although nothing slides.
// Dropping τ* for such pairs (the earlier rule) removes part of the normal force balance, and a
// plane wave between free-slip walls is no longer one-dimensional
// (tests/numerics/test_plane_wave_walls.cpp).
//
// The rule. Of each side's (reconstructed) state remove what a frictionless interface cannot
// transmit, then solve the ordinary acoustic contact problem on what is left:
//   slip    the part s of the tangential jump (v_r − v_l)·T that is slip: each side's v_T moves
//           by s/2 towards the other's (no resistance to sliding; the mean v_T is kept):
//             u ± n_T s/2,  w ± n_N s/2      (v·T = u n_T + w n_N);
//   stress  σ' = σ − σ_NT (N⊗T + T⊗N)  (no interface shear):
//             σn' = σn − 2 n_N n_T σ_NT,   τ' = τ − (n_N² − n_T²) σ_NT.
// Traction T* = σn*' n + τ*' t. One contact velocity v* = u*' n + w*' t for both sides, so the
// pair's powers are equal and opposite (energy exact, method.md §3). Released, as any contact
// (method.md §5), if the traction would pull the left side across the interface,
// (T*·N)(n·N) > 0: then T* = 0 and each side moves with its own characteristic velocity.
// Slip: first order takes the whole jump; MUSCL the part that the two sides' velocity gradients
// do not explain (contact_slip), bounded by the jump with minmod, so a smooth field across the
// interface (a plane wave along a wall, a body against its mirror image) keeps its jump and the
// dissipation a bonded pair would have.
// With N = n this is the pair-frame rule (τ' = 0, w' the mean). Where σ_NT = 0 and nothing
// slips, σ' = σ and the states are untouched: the bonded solution exactly.
//
// N: interface_normal(), from the two rows' foreign colour gradients (gradient_pass.cpp).
//
// Orientation: evaluated from the other side (sides swapped, n → −n, t → −t, N → −N) every
// quantity here is the exact mirror — n_N, n_T, σ_NT, the slip and the release test are
// invariant, the shifted u, w change sign exactly — so T*(a, b) = −T*(b, a) bit for bit
// (tests/numerics/test_pair_kernel.cpp, the swap test).
#include "shard/interaction/limiters.hpp"
#include "shard/riemann/acoustic_riemann.hpp"
#include "shard/simd/pack.hpp"

namespace shard::frictionless {

/// The unit interface normal of a sliding pair from the left and right rows' foreign colour
/// gradients c_l, c_r (each Σ_f V_f ∇W over that row's partners across a sliding contact, so
/// each points from the row towards the other side):
///     N = (c_l − c_r) / |c_l − c_r|,
/// antisymmetric in the sides. Where the difference vanishes against the two (nothing known,
/// e.g. no gradient pass ran), the pair direction n.
template <class R>
SHARD_INLINE void interface_normal(R clx, R cly, R crx, R cry, R nx, R ny, R& Nx, R& Ny) {
  using simd::select, simd::sqrt;
  const R mx = clx - crx, my = cly - cry;
  const R m2 = mx * mx + my * my;
  const R c2 = clx * clx + cly * cly + (crx * crx + cry * cry);
  const auto known = m2 > R(1e-6) * c2 && m2 > R(0.0);
  const R inv = R(1.0) / sqrt(select(known, m2, R(1.0)));
  Nx = select(known, mx * inv, nx);
  Ny = select(known, my * inv, ny);
}

/// The colour gradient a row takes for its contacts with body B where more than one other
/// body lies within its support (an interface meeting another, e.g. a flyer striking a target
/// of two bodies): B's own colour gradient c_B = Σ_{f∈B} V_f ∇W plus those of the other bodies
/// K that lie on B's side of the row, c_K·c_B > 0:
///     c^(B) = c_B + Σ_{K≠B, c_K·c_B>0} c_K.
/// Why: the sum over all other bodies (the body slot) blends the normals of two interfaces
/// where they meet — a target particle at the corner between the flyer and the other half of
/// the target gets a normal half-way between the impact face and the split — and c_B alone
/// tilts where B ends within the support (the flyer sees each target half as a quarter plane);
/// what lies beyond the interface with B, seen from the row, is B and whatever lies on B's
/// side. On the lattice of a flyer striking a split target (h = 1.5 Δ), the mean angle error
/// of the pair normals near the junction (|W'|-weighted) is 7.9° with the body slot, 2.7° with
/// c_B alone, 0.7° with c^(B) (the flyer's contacts exact; the split's within 15.6°).
/// `cx`, `cy`: the n per-body colour gradients; `b` the slot of B.
template <class R>
SHARD_INLINE void interface_colour(const R* cx, const R* cy, int n, int b, R& ox, R& oy) {
  ox = cx[b];
  oy = cy[b];
  for (int k = 0; k < n; ++k) {
    if (k == b) continue;
    const bool same_side = cx[k] * cx[b] + cy[k] * cy[b] > R(0.0);
    if (same_side) {
      ox = ox + cx[k];
      oy = oy + cy[k];
    }
  }
}

/// σ_NT = T·σ·N of a symmetric in-plane stress (or of a stress increment).
template <class R>
SHARD_INLINE R interface_shear(R sxx, R syy, R sxy, R Nx, R Ny) {
  const R Tx = -Ny, Ty = Nx;
  return Tx * (sxx * Nx + sxy * Ny) + Ty * (sxy * Nx + syy * Ny);
}

/// Slip of a sliding pair: the jump of v_T = v·T that the two sides' own velocity gradients
/// do not explain,
///     s = (v_r − v_l)·T − ½ ((∇v_l + ∇v_r) d)·T,      d = x_r − x_l,
/// with ∇v as (vxx, vxy, vyx, vyy) = ∂v_a/∂x_b. A smooth field gives s = O(|d|²), two bodies
/// sliding at V give s = V whatever the pair's direction.
template <class R>
SHARD_INLINE R contact_slip(R vlx, R vly, R vrx, R vry, const R gl[4], const R gr[4], R dx, R dy, R Nx,
                            R Ny) {
  const R Tx = -Ny, Ty = Nx;
  const R gxx = gl[0] + gr[0], gxy = gl[1] + gr[1], gyx = gl[2] + gr[2], gyy = gl[3] + gr[3];
  const R ex = R(0.5) * (gxx * dx + gxy * dy), ey = R(0.5) * (gyx * dx + gyy * dy);
  return (vrx - vlx) * Tx + (vry - vly) * Ty - (ex * Tx + ey * Ty);
}

/// Slip between two sides as the partner pass of the gradients takes it (pair_kernel.hpp
/// slip_free_velocity): the jump of v_T that the velocity gradients do not explain, estimated
/// from each side's gradient alone and limited,
///     s = minmod(s_l, s_r),   s_k = (v_r − v_l)·T − [(∂v_T/∂T)_k d_T − (∂v_N/∂T)_k d_N],
/// d_T = d·T, d_N = d·N. Two choices, both because the partner pass reads first-pass
/// gradients, one-sided across the interface:
///   - the normal derivative of v_T from the interface being shear-free (σ_NT = 0 on both
///     sides, so its rate, the shear rate ∂v_T/∂N + ∂v_N/∂T, vanishes there): a one-sided
///     stencil's own ∂v_T/∂N carries an error ∝ h ∂²v_T/∂T², at a plane front running along
///     the interface a spurious slip of a fair part of the jump (the 20-row strips' wall rows
///     sat 0.5–0.8 % low with it);
///   - the two one-sided estimates, not their mean: where v_T varies along T with a monotone
///     derivative between the two sides (a front), the jump lies between the two sides'
///     linear predictions, so s_l and s_r differ in sign and no slip is taken; the mean
///     (the trapezoidal rule) kept a remainder ∝ d_T³ ∂³v_T/∂T³, of the order of the jump at
///     a front a few spacings wide.
/// Two bodies sliding at V give s_l = s_r = V. s T does not depend on the sign of N.
template <class R>
SHARD_INLINE R shear_free_slip(R vlx, R vly, R vrx, R vry, const R gl[4], const R gr[4], R dx, R dy, R Nx,
                               R Ny) {
  const R Tx = -Ny, Ty = Nx;
  const R dT = dx * Tx + dy * Ty, dN = dx * Nx + dy * Ny;
  const R jump = (vrx - vlx) * Tx + (vry - vly) * Ty;
  auto left_over = [&](const R g[4]) {
    const R wx = g[0] * Tx + g[1] * Ty, wy = g[2] * Tx + g[3] * Ty;  // (∇v) T
    return jump - ((wx * Tx + wy * Ty) * dT - (wx * Nx + wy * Ny) * dN);
  };
  return Minmod::limit(left_over(gl), left_over(gr));
}

/// The result of the frictionless contact in the pair frame (n, t): traction on the left
/// side σn* n + τ* t, and the contact velocities each side sees.
template <class R>
struct Result {
  R Tx, Ty, vlx, vly, vrx, vry;
};

/// The frictionless contact above. `l`, `r`: the two sides' states at the contact point in
/// the pair frame (n from l to r, t = (−n_y, n_x)); `snt_l`, `snt_r`: their σ_NT there; N the
/// unit interface normal from l's side towards r's; `slip`: the part of the tangential jump
/// that is slip.
template <class R>
SHARD_INLINE Result<R> contact(ContactStateT<R> l, ContactStateT<R> r, R snt_l, R snt_r, R nx, R ny, R Nx,
                               R Ny, R slip) {
  using simd::select;
  const R tx = -ny, ty = nx;
  const R Tx = -Ny, Ty = Nx;
  const R nN = nx * Nx + ny * Ny, nT = nx * Tx + ny * Ty;
  const ContactStateT<R> l0 = l, r0 = r;
  const R h = R(0.5) * slip;
  l.u = l.u + nT * h;
  l.w = l.w + nN * h;
  r.u = r.u - nT * h;
  r.w = r.w - nN * h;
  const R a = R(2.0) * nN * nT, b = nN * nN - nT * nT;
  l.sn = l.sn - a * snt_l;
  l.tau = l.tau - b * snt_l;
  r.sn = r.sn - a * snt_r;
  r.tau = r.tau - b * snt_r;
  const ContactSolutionT<R> s = AcousticRiemann::solve(l, r);
  const R Fx = s.sn * nx + s.tau * tx, Fy = s.sn * ny + s.tau * ty;
  const auto opens = (Fx * Nx + Fy * Ny) * nN > R(0.0);
  // Released: each side at its free characteristic velocity (u ∓ σn/Z, w ∓ τ/Zs), from its
  // own reconstructed state.
  const R one(1.0), zero(0.0);
  const R ul = AcousticRiemann::free_velocity_left(l0.u, l0.sn, l0.Z);
  const R ur = AcousticRiemann::free_velocity_right(r0.u, r0.sn, r0.Z);
  const R wl = select(l0.Zs > zero, AcousticRiemann::free_velocity_left(l0.w, l0.tau, select(l0.Zs > zero, l0.Zs, one)), l0.w);
  const R wr = select(r0.Zs > zero, AcousticRiemann::free_velocity_right(r0.w, r0.tau, select(r0.Zs > zero, r0.Zs, one)), r0.w);
  const R vx = s.u * nx + s.w * tx, vy = s.u * ny + s.w * ty;
  Result<R> out;
  out.Tx = select(opens, zero, Fx);
  out.Ty = select(opens, zero, Fy);
  out.vlx = select(opens, ul * nx + wl * tx, vx);
  out.vly = select(opens, ul * ny + wl * ty, vy);
  out.vrx = select(opens, ur * nx + wr * tx, vx);
  out.vry = select(opens, ur * ny + wr * ty, vy);
  return out;
}

}  // namespace shard::frictionless
