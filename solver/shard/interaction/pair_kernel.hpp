#pragma once
// The contact-SPH pair kernel (method.md §3, §5): every formula of a particle pair, as pure
// functions on plain numbers. The drivers (pair_pass.cpp, gradient_pass.cpp) only loop,
// gather and accumulate; they call these with R = double-like packs of one pair per lane
// (simd/pack.hpp), or R = Pack<1> for the scalar reference, and the unit tests call them on
// hand-placed particles.
//
// One orientation for every pair, by construction: each particle evaluates its pairs in its
// own frame (itself the left side, n from it to the neighbour), and every formula below is
// written so that the evaluation from the other side — sides swapped, n → −n, t → −t — is
// the exact mirror: projections change sign exactly (u, w) or not at all (σn, τ), sums are
// grouped symmetrically (the Riemann numerators add the two sides' terms before the stress
// difference), the limiters are odd functions and min() is symmetric. So the traction is
// exactly antisymmetric, T(a, b) = −T(b, a), and the contact velocities agree, bit for bit,
// without choosing an order (tests/numerics/test_pair_kernel.cpp, the swap test).
//
// Fused multiply–adds (simd::fma, one rounding on targets with FMA) only where they keep that
// mirror: within one side's own terms (a projection, an increment, a traction from σ*, τ*) the
// mirror flips signs, and fma(−a, b, −c) = −fma(a, b, c) exactly; across the sides only where
// the fused product is itself symmetric (Z_l Z_r (u_r − u_l) onto the symmetric sum in the
// Riemann solve). A sum of one product from each side stays two products and one addition.
#include "shard/interaction/contact_rule.hpp"
#include "shard/interaction/frictionless_contact.hpp"
#include "shard/interaction/limiters.hpp"
#include "shard/interaction/pair_inputs.hpp"
#include "shard/kernels/kernel.hpp"
#include "shard/riemann/acoustic_riemann.hpp"
#include "shard/simd/pack.hpp"

namespace shard {

/// A particle as the pair kernel reads it: one row of the pair inputs (pair_inputs.hpp).
template <class R>
struct PairParticle {
  R px, py, bx, by; // position p + b (pair_inputs.hpp): the pair vector is b_j + (p_j − x_i)
  R vx, vy;         // velocity
  R sxx, syy, sxy;  // in-plane Cauchy stress −P I + S
  R Z, Zs, c3;      // ρ c_L, ρ c_S, c_L/3
  R vol;            // V = m/ρ, or the axisymmetric area A
  R body, flags;    // body index; row_flags(): contact rule + 4 if fully failed
  R axx, ayy, axy;  // Gray–Monaghan artificial stress A (read only when it is on)
  R g[PairInputs::kGrads];  // corrected gradients (read only by MUSCL), then the foreign colour
                            // gradient (sliding contacts; zero where not read)
};

/// First-order reconstruction: each side's own state at the contact point.
struct FirstOrder {
  static constexpr bool needs_gradients = false;
};

/// MUSCL: extrapolate each side to the midpoint x_i + x_ij/2 with its corrected gradient,
/// limited against the pair difference; first order where the pair closes faster than
/// min(c_i, c_j)/3 (strong-shock fallback, method.md §3).
template <class Limiter_>
struct MusclPolicy {
  static constexpr bool needs_gradients = true;
  using limiter = Limiter_;
};
using MusclMinmod = MusclPolicy<Minmod>;
using MusclVanLeer = MusclPolicy<VanLeer>;

/// Pair geometry from the pair vector d = x_b − x_a: r, n = d/r, |W'(r)| (and W(r) for the
/// artificial stress).
template <class R>
struct PairGeometry {
  R r2, r, nx, ny, wd;
};

/// r² of the pair vector, the same in every pass (the gradient pass's support test decides
/// which entries the pair pass visits) and even in d.
template <class R>
SHARD_INLINE R pair_distance2(R dx, R dy) {
  return simd::fma(dx, dx, dy * dy);
}

template <class R>
SHARD_INLINE PairGeometry<R> pair_geometry(R dx, R dy, const Kernel& k) {
  using simd::sqrt;
  PairGeometry<R> g;
  g.r2 = pair_distance2(dx, dy);
  g.r = sqrt(g.r2);
  const R inv_r = R(1.0) / g.r;
  g.nx = dx * inv_r;
  g.ny = dy * inv_r;
  g.wd = k.abs_derivative(g.r);
  return g;
}

/// The contact of a pair: the traction on the left side, σ*·n (the right side receives
/// −T), and the contact velocity each side sees (they differ only where the contact is
/// released: each side then moves with its own characteristic velocity).
template <class R>
struct PairContactT {
  R Tx, Ty;
  R vlx, vly, vrx, vry;
};

namespace kernel_detail {

/// The pair direction n and the products of its components that the stress projections
/// use: n_x², n_y², 2 n_x n_y, n_x n_y and n_x² − n_y², formed once per pair. All are even in
/// n, so the projections below are as exact under n → −n as the vector forms.
template <class R>
struct PairFrame {
  R nx, ny, nxx, nyy, nxy2, nxy, dn;
};

template <class R>
SHARD_INLINE PairFrame<R> pair_frame(R nx, R ny) {
  const R nxy = nx * ny;
  return {nx, ny, nx * nx, ny * ny, nxy + nxy, nxy, nx * nx - ny * ny};
}

/// σn = n·σ·n and τ = t·σ·n, t = (−n_y, n_x), of an in-plane stress (or a stress increment):
/// σ_xx n_x² + σ_yy n_y² + 2 σ_xy n_x n_y and (σ_yy − σ_xx) n_x n_y + σ_xy (n_x² − n_y²).
template <class R>
SHARD_INLINE void normal_shear(R sxx, R syy, R sxy, const PairFrame<R>& f, R& sn, R& tau) {
  using simd::fma;
  sn = fma(sxx, f.nxx, fma(syy, f.nyy, sxy * f.nxy2));
  tau = fma(syy - sxx, f.nxy, sxy * f.dn);
}

/// Project a particle on the pair frame (method.md §1): u = v·n, w = v·t, σn = n·σ·n,
/// τ = t·σ·n, t = (−n_y, n_x).
template <class R>
SHARD_INLINE ContactStateT<R> project(const PairParticle<R>& p, const PairFrame<R>& f) {
  using simd::fma;
  ContactStateT<R> c;
  c.u = fma(p.vx, f.nx, p.vy * f.ny);
  c.w = fma(p.vy, f.nx, -(p.vx * f.ny));
  normal_shear(p.sxx, p.syy, p.sxy, f, c.sn, c.tau);
  c.Z = p.Z;
  c.Zs = p.Zs;
  return c;
}

template <class R>
SHARD_INLINE ContactStateT<R> project(const PairParticle<R>& p, R nx, R ny) {
  return project(p, pair_frame(nx, ny));
}

/// Increments of (u, w, σn, τ) over the pair vector d from a particle's gradients.
template <class R>
SHARD_INLINE void increments(const PairParticle<R>& p, R dx, R dy, const PairFrame<R>& f, R out[4]) {
  using G = PairInputs;
  using simd::fma;
  const R dvx = fma(p.g[G::vxx], dx, p.g[G::vxy] * dy);  // (∇v) d
  const R dvy = fma(p.g[G::vyx], dx, p.g[G::vyy] * dy);
  out[0] = fma(dvx, f.nx, dvy * f.ny);
  out[1] = fma(dvy, f.nx, -(dvx * f.ny));
  normal_shear(fma(p.g[G::sxx_x], dx, p.g[G::sxx_y] * dy), fma(p.g[G::syy_x], dx, p.g[G::syy_y] * dy),
               fma(p.g[G::sxy_x], dx, p.g[G::sxy_y] * dy), f, out[2], out[3]);
}

/// The contact rule of the pair (method.md §5), symmetric in the two sides: the stronger of
/// the rows' own rules (images carry their plane's), sliding between different bodies, and
/// no tension between two fully failed particles. 0 bonded, 1 no tension, 2 sliding.
template <class R>
SHARD_INLINE R pair_rule(const PairParticle<R>& l, const PairParticle<R>& r) {
  using simd::max, simd::select;
  const auto failed_l = l.flags >= R(4.0), failed_r = r.flags >= R(4.0);
  const R rule_l = select(failed_l, l.flags - R(4.0), l.flags);
  const R rule_r = select(failed_r, r.flags - R(4.0), r.flags);
  R rule = max(rule_l, rule_r);
  rule = select(l.body != r.body, R(static_cast<double>(ContactRule::sliding)), rule);
  return select(failed_l && failed_r, max(rule, R(static_cast<double>(ContactRule::no_tension))), rule);
}

}  // namespace kernel_detail

/// The contact of a pair (left l, right r, d = x_r − x_l, n = d/|d|): reconstruct both
/// sides to the contact point, solve the acoustic Riemann problem (riemann/acoustic_riemann.hpp),
/// apply the contact rule (method.md §5). `rule` as from kernel_detail::pair_rule. Sliding
/// contacts are frictionless in the interface's frame (frictionless_contact.hpp); that branch
/// runs only when a lane has one.
template <class Recon, class R>
SHARD_INLINE PairContactT<R> contact_pair(const PairParticle<R>& l, const PairParticle<R>& r, R dx, R dy, R nx,
                             R ny, R rule) {
  using simd::min, simd::select;
  using kernel_detail::project;
  using G = PairInputs;
  const kernel_detail::PairFrame<R> frame = kernel_detail::pair_frame(nx, ny);
  ContactStateT<R> L = project(l, frame);
  ContactStateT<R> Rt = project(r, frame);
  [[maybe_unused]] decltype(L.u > R(0.0)) smooth{};
  if constexpr (Recon::needs_gradients) {
    using Lim = typename Recon::limiter;
    R a[4], b[4];
    kernel_detail::increments(l, dx, dy, frame, a);
    kernel_detail::increments(r, dx, dy, frame, b);
    // Strong shock: the pair closes faster than min(c_l, c_r)/3 → first order. The rows hold
    // c/3 (a correctly rounded division is monotonic, so min(c_l/3, c_r/3) is min(c_l, c_r)/3).
    smooth = !(L.u - Rt.u > min(l.c3, r.c3));
    const R du = Rt.u - L.u, dw = Rt.w - L.w, dsn = Rt.sn - L.sn, dtau = Rt.tau - L.tau;
    // ±½ × the limited increment is exact, so fusing it changes no bit and saves a product.
    using simd::fma;
    const R half(0.5), mhalf(-0.5);
    const R lu = fma(half, Lim::limit(a[0], du), L.u), lw = fma(half, Lim::limit(a[1], dw), L.w);
    const R lsn = fma(half, Lim::limit(a[2], dsn), L.sn), ltau = fma(half, Lim::limit(a[3], dtau), L.tau);
    const R ru = fma(mhalf, Lim::limit(b[0], du), Rt.u), rw = fma(mhalf, Lim::limit(b[1], dw), Rt.w);
    const R rsn = fma(mhalf, Lim::limit(b[2], dsn), Rt.sn), rtau = fma(mhalf, Lim::limit(b[3], dtau), Rt.tau);
    L.u = select(smooth, lu, L.u);
    L.w = select(smooth, lw, L.w);
    L.sn = select(smooth, lsn, L.sn);
    L.tau = select(smooth, ltau, L.tau);
    Rt.u = select(smooth, ru, Rt.u);
    Rt.w = select(smooth, rw, Rt.w);
    Rt.sn = select(smooth, rsn, Rt.sn);
    Rt.tau = select(smooth, rtau, Rt.tau);
  }
  const ContactSolutionT<R> s = AcousticRiemann::solve(L, Rt);

  // Bonded (and a no-tension contact that holds): the Riemann state. A no-tension contact
  // pulled apart is released: no traction, each side at its free characteristic velocity.
  const auto released = rule == R(static_cast<double>(ContactRule::no_tension)) && s.sn > R(0.0);
  const auto sliding = rule == R(static_cast<double>(ContactRule::sliding));
  R u_l = s.u, u_r = s.u, w_l = s.w, w_r = s.w, sn = s.sn, tau = s.tau;
  if (simd::any(released)) {  // uniform in a body's interior: most pairs skip this
    const R one(1.0), zero(0.0);
    const R ul = AcousticRiemann::free_velocity_left(L.u, L.sn, L.Z);
    const R ur = AcousticRiemann::free_velocity_right(Rt.u, Rt.sn, Rt.Z);
    const R wl = select(L.Zs > zero, AcousticRiemann::free_velocity_left(L.w, L.tau, select(L.Zs > zero, L.Zs, one)), L.w);
    const R wr = select(Rt.Zs > zero, AcousticRiemann::free_velocity_right(Rt.w, Rt.tau, select(Rt.Zs > zero, Rt.Zs, one)), Rt.w);
    u_l = select(released, ul, u_l);
    u_r = select(released, ur, u_r);
    w_l = select(released, wl, w_l);
    w_r = select(released, wr, w_r);
    sn = select(released, zero, sn);
    tau = select(released, zero, tau);
  }
  const R tx = -ny, ty = nx;
  PairContactT<R> out;
  out.vlx = simd::fma(u_l, nx, w_l * tx);
  out.vly = simd::fma(u_l, ny, w_l * ty);
  out.vrx = simd::fma(u_r, nx, w_r * tx);
  out.vry = simd::fma(u_r, ny, w_r * ty);
  out.Tx = simd::fma(sn, nx, tau * tx);
  out.Ty = simd::fma(sn, ny, tau * ty);
  if (simd::any(sliding)) {  // interfaces and free-slip walls only
    R Nx, Ny;
    frictionless::interface_normal(l.g[G::colour_x], l.g[G::colour_y], r.g[G::colour_x], r.g[G::colour_y], nx,
                                   ny, Nx, Ny);
    // σ_NT of both sides at the contact point, reconstructed like the pair-frame stresses.
    R snt_l = frictionless::interface_shear(l.sxx, l.syy, l.sxy, Nx, Ny);
    R snt_r = frictionless::interface_shear(r.sxx, r.syy, r.sxy, Nx, Ny);
    // The tangential jump at the contact point; all of it is slip at first order.
    const R Tx = -Ny, Ty = Nx;
    const R jump = (Rt.u - L.u) * (nx * Tx + ny * Ty) + (Rt.w - L.w) * (tx * Tx + ty * Ty);
    R slip = jump;
    if constexpr (Recon::needs_gradients) {
      using Lim = typename Recon::limiter;
      const R il = frictionless::interface_shear(l.g[G::sxx_x] * dx + l.g[G::sxx_y] * dy,
                                                 l.g[G::syy_x] * dx + l.g[G::syy_y] * dy,
                                                 l.g[G::sxy_x] * dx + l.g[G::sxy_y] * dy, Nx, Ny);
      const R ir = frictionless::interface_shear(r.g[G::sxx_x] * dx + r.g[G::sxx_y] * dy,
                                                 r.g[G::syy_x] * dx + r.g[G::syy_y] * dy,
                                                 r.g[G::sxy_x] * dx + r.g[G::sxy_y] * dy, Nx, Ny);
      const R diff = snt_r - snt_l, half(0.5);
      snt_l = select(smooth, snt_l + half * Lim::limit(il, diff), snt_l);
      snt_r = select(smooth, snt_r - half * Lim::limit(ir, diff), snt_r);
      const R gl[4] = {l.g[G::vxx], l.g[G::vxy], l.g[G::vyx], l.g[G::vyy]};
      const R gr[4] = {r.g[G::vxx], r.g[G::vxy], r.g[G::vyx], r.g[G::vyy]};
      const R cs = frictionless::contact_slip(l.vx, l.vy, r.vx, r.vy, gl, gr, dx, dy, Nx, Ny);
      slip = select(smooth, Minmod::limit(cs, jump), jump);
    }
    const frictionless::Result<R> f = frictionless::contact(L, Rt, snt_l, snt_r, nx, ny, Nx, Ny, slip);
    out.Tx = select(sliding, f.Tx, out.Tx);
    out.Ty = select(sliding, f.Ty, out.Ty);
    out.vlx = select(sliding, f.vlx, out.vlx);
    out.vly = select(sliding, f.vly, out.vly);
    out.vrx = select(sliding, f.vrx, out.vrx);
    out.vry = select(sliding, f.vry, out.vry);
  }
  return out;
}

/// One particle's rate sums, without its 1/ρ or ρ factors (interaction/rates.hpp applies
/// them): ρ-less dρ, acceleration ρ a, contact power ρ T*·v*, and the contact velocity
/// gradient L (method.md §3).
template <class R>
struct PairRatesT {
  R drho, ax, ay, power, Lxx, Lxy, Lyx, Lyy;
};

/// One pair's contribution to those sums: k2 = 2 V_b |W'| times the terms, u_a − u*, T*,
/// T*·v* and (v* − v_a) ⊗ n; add_pair_rates fuses each product onto its sum.
template <class R>
struct PairTermsT {
  R k2;
  R drho, ax, ay, power, Lxx, Lxy, Lyx, Lyy;
};

template <class R, class M>
SHARD_INLINE void add_pair_rates(PairRatesT<R>& acc, const PairTermsT<R>& c, M use) {
  using simd::fma, simd::select;
  acc.drho = select(use, fma(c.k2, c.drho, acc.drho), acc.drho);
  acc.ax = select(use, fma(c.k2, c.ax, acc.ax), acc.ax);
  acc.ay = select(use, fma(c.k2, c.ay, acc.ay), acc.ay);
  acc.power = select(use, fma(c.k2, c.power, acc.power), acc.power);
  acc.Lxx = select(use, fma(c.k2, c.Lxx, acc.Lxx), acc.Lxx);
  acc.Lxy = select(use, fma(c.k2, c.Lxy, acc.Lxy), acc.Lxy);
  acc.Lyx = select(use, fma(c.k2, c.Lyx, acc.Lyx), acc.Lyx);
  acc.Lyy = select(use, fma(c.k2, c.Lyy, acc.Lyy), acc.Lyy);
}

/// Everything neighbour b contributes to particle a: the contact of the pair in a's frame
/// (a left, n from a to b; exactly the mirror of b's evaluation, see the top of the file)
/// and a's rate terms. (dx, dy) = x_b − x_a, `geo` its geometry. With the artificial stress
/// on (`kArtificial`), bonded contacts add the Gray–Monaghan traction f⁴ (A_a + A_b)/2 · n,
/// f = W(r)/W(Δ) (artificial_stress.hpp), `inv_w_dx` = 1/W(Δ).
template <class Recon, bool kArtificial, class R>
SHARD_INLINE PairTermsT<R> pair_rates(const PairParticle<R>& a, const PairParticle<R>& b, R dx, R dy,
                                      const PairGeometry<R>& geo, const Kernel& kernel, R inv_w_dx,
                                      PairContactT<R>* contact_out = nullptr) {
  using simd::select;
  const R rule = kernel_detail::pair_rule(a, b);
  PairContactT<R> pc = contact_pair<Recon>(a, b, dx, dy, geo.nx, geo.ny, rule);
  if constexpr (kArtificial) {
    const R f = kernel.value(geo.r) * inv_w_dx;
    const R f4 = R(0.5) * f * f * f * f;
    const R axx = a.axx + b.axx, ayy = a.ayy + b.ayy, axy = a.axy + b.axy;
    const auto bonded = rule == R(0.0);
    pc.Tx = select(bonded, simd::fma(f4, simd::fma(axx, geo.nx, axy * geo.ny), pc.Tx), pc.Tx);
    pc.Ty = select(bonded, simd::fma(f4, simd::fma(axy, geo.nx, ayy * geo.ny), pc.Ty), pc.Ty);
  }
  if (contact_out) *contact_out = pc;
  const R dvx = pc.vlx - a.vx, dvy = pc.vly - a.vy;  // v* − v_a
  PairTermsT<R> o;
  o.k2 = R(2.0) * b.vol * geo.wd;  // 2 V_b |W'|
  o.drho = -simd::fma(dvx, geo.nx, dvy * geo.ny);  // u_a − u*
  o.ax = pc.Tx;
  o.ay = pc.Ty;
  o.power = simd::fma(pc.Tx, pc.vlx, pc.Ty * pc.vly);  // contact power T*·v*
  o.Lxx = dvx * geo.nx;
  o.Lxy = dvx * geo.ny;
  o.Lyx = dvy * geo.nx;
  o.Lyy = dvy * geo.ny;
  return o;
}

/// Whether neighbour b enters a's corrected gradients in the first pass: within a body and
/// its symmetry images, so material interfaces stay sharp. The partner pass
/// (gradient_pass.cpp) adds the contact partners of one material (contact_holds,
/// slip_free_velocity) — a body's own images across a free-slip plane and other bodies of its
/// material alike, so a body on a free-slip wall still sees what it would see facing its
/// mirrored twin.
template <class R>
SHARD_INLINE auto gradient_partner(const PairParticle<R>& a, const PairParticle<R>& b) {
  return a.body == b.body && b.flags - simd::select(b.flags >= R(4.0), R(4.0), R(0.0)) == R(0.0);
}

/// The slots of a's foreign colour gradients (frictionless_contact.hpp) that neighbour b
/// enters: `body` if b belongs to another body (a particle or an image of one), `plane` if b is
/// an image across a free-slip, tension-free plane (an image of another body enters both).
/// Separate slots keep each interface's normal its own where an interface meets a wall.
template <class R>
struct ColourSlots {
  decltype(R(0.0) == R(0.0)) body, plane;
};

template <class R>
SHARD_INLINE ColourSlots<R> colour_slots(const PairParticle<R>& a, const PairParticle<R>& b) {
  const R rule_b = b.flags - simd::select(b.flags >= R(4.0), R(4.0), R(0.0));
  return {a.body != b.body, rule_b == R(static_cast<double>(ContactRule::sliding))};
}

/// Whether the contact of a and b holds in compression at first order: the acoustic contact
/// stress σn* = (Z_b σn_a + Z_a σn_b + Z_a Z_b (u_b − u_a))/(Z_a + Z_b) is not tensile.
/// Symmetric in a and b (n → −n leaves σn and u_b − u_a as they are).
template <class R>
SHARD_INLINE auto contact_holds(const PairParticle<R>& a, const PairParticle<R>& b, R nx, R ny) {
  const ContactStateT<R> l = kernel_detail::project(a, nx, ny), r = kernel_detail::project(b, nx, ny);
  return !(b.Z * l.sn + a.Z * r.sn + a.Z * b.Z * (r.u - l.u) > R(0.0));
}

/// A contact partner's velocity as a's gradient stencil takes it (gradient_pass.cpp, the
/// partner pass): b's velocity less the slip between the two sides,
///     v_b − s T,   s = minmod(shear_free_slip, (v_b − v_a)·T)      (frictionless_contact.hpp),
/// with the interface normal N from the rows' colour gradients as the pair pass takes it and
/// the first-pass (one-sided) velocity gradients of both rows. A smooth field across the contact
/// (a plane wave along a wall, a body against its mirror image) keeps b's velocity; two bodies sliding at V lose the jump V, so the
/// slip does not enter a's velocity gradient (no shear rate, no friction through the
/// deviator). Own images and other bodies are treated alike, so a body on a free-slip wall
/// still sees what it would see facing its mirrored twin. s T does not depend on the sign of N.
template <class R>
SHARD_INLINE void slip_free_velocity(const PairParticle<R>& a, const PairParticle<R>& b, R dx, R dy, R nx, R ny,
                                     R& vx, R& vy) {
  using G = PairInputs;
  R Nx, Ny;
  frictionless::interface_normal(a.g[G::colour_x], a.g[G::colour_y], b.g[G::colour_x], b.g[G::colour_y], nx, ny,
                                 Nx, Ny);
  const R Tx = -Ny, Ty = Nx;
  const R jump = (b.vx - a.vx) * Tx + (b.vy - a.vy) * Ty;
  const R ga[4] = {a.g[G::vxx], a.g[G::vxy], a.g[G::vyx], a.g[G::vyy]};
  const R gb[4] = {b.g[G::vxx], b.g[G::vxy], b.g[G::vyx], b.g[G::vyy]};
  const R s = Minmod::limit(frictionless::shear_free_slip(a.vx, a.vy, b.vx, b.vy, ga, gb, dx, dy, Nx, Ny), jump);
  vx = b.vx - s * Tx;
  vy = b.vy - s * Ty;
}

/// Adds neighbour b's contributions to a's gradient sums (method.md §3) in the lanes of `use`:
/// the correction matrix M_ab = Σ V_b (∇_a W)_a (x_ab)_b and Σ V_b (q_b − q_a) ∇_a W for the
/// first F of q = v_x, v_y, σ_xx, σ_yy, σ_xy (F = 5 for MUSCL, 2 when only the deviator's
/// velocity gradient is wanted), each term fused onto its sum. (dx, dy) = x_b − x_a.
template <int F, class R, class M>
SHARD_INLINE void add_gradient_terms(const PairParticle<R>& a, const PairParticle<R>& b, R dx, R dy, R wd_over_r,
                                     M use, R acc[4 + 2 * F]) {
  using simd::fma, simd::select;
  const R Vw = b.vol * wd_over_r;
  const R Vgx = Vw * dx, Vgy = Vw * dy;  // V_b ∇_a W
  const R dq[5] = {b.vx - a.vx, b.vy - a.vy, b.sxx - a.sxx, b.syy - a.syy, b.sxy - a.sxy};
  const R d[2] = {dx, dy};
  for (int k = 0; k < 4; ++k) acc[k] = select(use, fma(k < 2 ? Vgx : Vgy, d[k % 2], acc[k]), acc[k]);
  for (int f = 0; f < F; ++f) {
    acc[4 + 2 * f] = select(use, fma(dq[f], Vgx, acc[4 + 2 * f]), acc[4 + 2 * f]);
    acc[5 + 2 * f] = select(use, fma(dq[f], Vgy, acc[5 + 2 * f]), acc[5 + 2 * f]);
  }
}

}  // namespace shard
