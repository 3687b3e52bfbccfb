// Pair sums of contact SPH (method.md §3) and the axisymmetric source terms (§4).
#include "shard/interaction/rates.hpp"

#include <cmath>

#include "shard/interaction/pair_interaction.hpp"
#include "shard/interaction/thread_accumulator.hpp"

namespace shard {

void Rates::resize(std::size_t n, bool axisymmetric) {
  for (auto* v : {&drho, &ax, &ay, &power, &Lxx, &Lxy, &Lyx, &Lyy, &Lzz}) v->assign(n, 0.0);
  for (auto* v : {&hx, &hy, &de_hoop}) {
    if (axisymmetric)
      v->assign(n, 0.0);
    else
      v->clear();
  }
}

void InteractionDriver::compute(const ParticleStore& s, const PairList& pairs,
                                const Boundaries& b, Rates& out) {
  pack_particles(s, opt_.geometry,
                 [&](std::size_t g) { return b.contact_rule(s, g); }, packed_);
  ghost_frames_.resize(s.n_ghost());
  for (std::size_t q = 0; q < s.n_ghost(); ++q) {
    const GhostTransform& t = b.transform(s, s.n_owned + q);
    ghost_frames_[q] = GhostFrame{t.R, t.b, s.ghost_source[q]};
  }
  out.resize(s.n_owned, opt_.geometry == Geometry::axisymmetric);
  if (opt_.artificial_stress > 0.0) {
    art_.resize(packed_.size());
    const double eps = opt_.artificial_stress;
#pragma omp parallel for schedule(static)
    for (std::size_t k = 0; k < packed_.size(); ++k) {
      const PackedParticle& p = packed_[k];
      art_[k] = artificial_stress(PlaneStress{p.sxx, p.syy, p.sxy}, eps);
    }
  } else {
    art_.clear();
  }
  const bool gradient_deviator = s.has_deviator && opt_.deviator_rate == DeviatorRate::gradient;
  if (opt_.reconstruction == Reconstruction::first_order) {
    if (gradient_deviator) compute_gradients(s, pairs, b, /*with_stress=*/false);
    pair_pass<FirstOrder>(s, pairs, out);
  } else {
    compute_gradients(s, pairs, b, /*with_stress=*/true);
    if (opt_.limiter == Limiter::minmod)
      pair_pass<MusclMinmod>(s, pairs, out);
    else
      pair_pass<MusclVanLeer>(s, pairs, out);
  }
  if (gradient_deviator) use_gradient_for_deviator(s, out);
  if (opt_.geometry == Geometry::axisymmetric) source_terms(s, out);
}

template <class Recon>
void InteractionDriver::pair_pass(const ParticleStore& s, const PairList& pairs, Rates& out) {
  const std::size_t no = s.n_owned;
  const PackedParticle* P = packed_.data();
  const GhostFrame* GF = ghost_frames_.data();
  const FieldGradients* G = Recon::needs_gradients ? grad_.data() : nullptr;
  const Kernel kern = kernel_;
  const double support2 = kern.support() * kern.support();
  const ArtificialStress* A = art_.empty() ? nullptr : art_.data();
  const double inv_w_dx = A ? 1.0 / kern.value(opt_.spacing) : 0.0;
  // Accumulators: dρ, a_x, a_y, power, L_xx, L_xy, L_yx, L_yy (rates without the 1/ρ or ρ
  // factors, applied in store_fn).
  constexpr int K = 8;
  auto pair_fn = [&](std::size_t p, double* acc) __attribute__((always_inline)) {
    const std::size_t i = static_cast<std::size_t>(pairs.i[p]);
    const std::size_t j = static_cast<std::size_t>(pairs.j[p]);
    // Copies, not references: the accumulator writes below cannot alias them, so the
    // compiler keeps the pair in registers.
    const PackedParticle a = P[i];
    const PackedParticle c = P[j];
    Vec2 d(c.x - a.x, c.y - a.y);
    if (j >= no) {
      const GhostFrame& g = GF[j - no];
      const PackedParticle& src = P[static_cast<std::size_t>(g.source)];
      d = image_pair_vector(g, src.x, src.y, a.x, a.y);
    }
    const double r2 = d.squaredNorm();
    if (r2 >= support2) return;  // skin pairs of the Verlet list
    const double r = std::sqrt(r2);
    const double wd = kern.abs_derivative(r);
    const Vec2 n = d * (1.0 / r);
    // method.md §5: bodies slide on each other and separate; fully failed material carries
    // no tension; ghosts carry their plane's rule.
    ContactRule rule = a.body != c.body ? ContactRule::sliding : c.rule;
    if (a.failed && c.failed) rule = combine(rule, ContactRule::no_tension);
    const ParticleView vi{Vec2(a.vx, a.vy), {a.sxx, a.syy, a.sxy}, a.Z, a.Zs, a.c};
    const ParticleView vj{Vec2(c.vx, c.vy), {c.sxx, c.syy, c.sxy}, c.Z, c.Zs, c.c};
    PairContact pc = contact_pair<Recon>(vi, vj, G ? G + i : nullptr,
                                         G ? G + j : nullptr, d, n, rule);
    if (A && rule == ContactRule::bonded) {
      // Gray–Monaghan term (artificial_stress.hpp): ΔT* = f⁴ (A_i + A_j)/2 · n.
      const double f = kern.value(r) * inv_w_dx;
      const double f4 = 0.5 * f * f * f * f;
      const double axx = A[i].xx + A[j].xx, ayy = A[i].yy + A[j].yy, axy = A[i].xy + A[j].xy;
      pc.T += f4 * Vec2(axx * n.x() + axy * n.y(), axy * n.x() + ayy * n.y());
    }
    // i: coefficient 2 V_j |W'|; contributions follow method.md §3 with n from i to j.
    {
      const double k2 = 2.0 * c.vol * wd;
      const Vec2 dv = pc.v_i - vi.v;  // v* − v_i
      double* m = acc + i * K;
      m[0] -= k2 * dv.dot(n);           // ρ-less dρ: 2 V |W'| (u_i − u*)
      m[1] += k2 * pc.T.x();
      m[2] += k2 * pc.T.y();
      m[3] += k2 * pc.T.dot(pc.v_i);    // contact power T*·v*
      m[4] += k2 * dv.x() * n.x();
      m[5] += k2 * dv.x() * n.y();
      m[6] += k2 * dv.y() * n.x();
      m[7] += k2 * dv.y() * n.y();
    }
    if (j < no) {
      // j sees n_ji = −n and traction −T.
      const double k2 = 2.0 * a.vol * wd;
      const Vec2 dv = pc.v_j - vj.v;
      double* m = acc + j * K;
      m[0] += k2 * dv.dot(n);
      m[1] -= k2 * pc.T.x();
      m[2] -= k2 * pc.T.y();
      m[3] -= k2 * pc.T.dot(pc.v_j);
      m[4] -= k2 * dv.x() * n.x();
      m[5] -= k2 * dv.x() * n.y();
      m[6] -= k2 * dv.y() * n.x();
      m[7] -= k2 * dv.y() * n.y();
    }
  };
  auto store_fn = [&](std::size_t k, const double* m) {
    const double rho = P[k].rho;
    out.drho[k] = rho * m[0];
    out.ax[k] = m[1] / rho;
    out.ay[k] = m[2] / rho;
    out.power[k] = m[3] / rho;
    out.Lxx[k] = m[4];
    out.Lxy[k] = m[5];
    out.Lyx[k] = m[6];
    out.Lyy[k] = m[7];
  };
  accumulate_pairs<K>(no, pairs.size(), thread_acc_, pair_fn, store_fn);
}

void InteractionDriver::use_gradient_for_deviator(const ParticleStore& s, Rates& out) const {
  // NumericsOptions::deviator_rate: the deviatoric rate and spin from the corrected velocity
  // gradient; the trace seen by the density stays the contact one (drho is untouched). A
  // particle with too few neighbours for a gradient keeps its contact L.
#pragma omp parallel for schedule(static)
  for (std::size_t k = 0; k < s.n_owned; ++k) {
    if (!grad_valid_[k]) continue;
    const Mat2& g = grad_[k].dv;
    out.Lxx[k] = g(0, 0);
    out.Lxy[k] = g(0, 1);
    out.Lyx[k] = g(1, 0);
    out.Lyy[k] = g(1, 1);
  }
}

void InteractionDriver::source_terms(const ParticleStore& s, Rates& out) const {
  // method.md §4. We use the exact 1/y rather than the regularised y/(y² + (0.1h)²): owned
  // particles are kept at y >= 0.1h by reflect_axis(), so 1/y <= 10/h is bounded, while the
  // regularised form would damp the first lattice row (y = Δ/2) by 6.8 % at h = 1.3Δ and
  // break homologous expansion next to the axis (tests/numerics/test_axisymmetric.cpp).
  const std::size_t no = s.n_owned;
#pragma omp parallel for schedule(static)
  for (std::size_t k = 0; k < no; ++k) {
    const double inv_y = 1.0 / s.y[k];
    const double rho = s.rho[k];
    const double vy = s.vy[k];
    out.drho[k] += -rho * vy * inv_y;
    out.Lzz[k] = vy * inv_y;
    if (s.has_deviator) {
      out.hx[k] = s.sxy[k] * inv_y / rho;
      out.hy[k] = (s.syy[k] - s.szz[k]) * inv_y / rho;
      out.de_hoop[k] = (s.szz[k] - s.P[k]) * vy * inv_y / rho;
    } else {
      out.de_hoop[k] = -s.P[k] * vy * inv_y / rho;
    }
  }
}

}  // namespace shard
