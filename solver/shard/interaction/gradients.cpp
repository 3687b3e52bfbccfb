// Corrected gradients for the MUSCL reconstruction (method.md §3 "Higher order").
#include <cmath>

#include <Eigen/LU>

#include "shard/interaction/rates.hpp"
#include "shard/interaction/thread_accumulator.hpp"

namespace shard {

void InteractionDriver::compute_gradients(const ParticleStore& s, const PairList& pairs,
                                          const Boundaries& b, bool with_stress) {
  if (with_stress)
    gradient_pass<5>(s, pairs, b);
  else
    gradient_pass<2>(s, pairs, b);
}

template <int F>
void InteractionDriver::gradient_pass(const ParticleStore& s, const PairList& pairs,
                                      const Boundaries& b) {
  const std::size_t n = s.size();
  const std::size_t no = s.n_owned;
  grad_.resize(n);
  grad_valid_.resize(no);
  const PackedParticle* P = packed_.data();
  const GhostFrame* GF = ghost_frames_.data();
  const Kernel kern = kernel_;
  const double support2 = kern.support() * kern.support();
  // Accumulators per particle: M (4: M_ab = Σ V_j (∇W)_a (x_ij)_b), then Σ V_j Δq ∇W for
  // the first F of q = vx, vy, σxx, σyy, σxy (2 each): F = 5 for MUSCL, F = 2 when only the
  // deviator's velocity gradient is wanted (first order).
  constexpr int K = 4 + 2 * F;
  auto pair_fn = [&](std::size_t p, double* acc) __attribute__((always_inline)) {
    const std::size_t i = static_cast<std::size_t>(pairs.i[p]);
    const std::size_t j = static_cast<std::size_t>(pairs.j[p]);
    const PackedParticle a = P[i];  // copies: no aliasing with the accumulators
    const PackedParticle c = P[j];
    // Gradients within a body and its symmetry images only: interfaces stay sharp, and a
    // body on a contact wall sees exactly what it would see facing its mirrored twin.
    if (a.body != c.body || c.rule != ContactRule::bonded) return;
    double dx = c.x - a.x, dy = c.y - a.y;
    if (j >= no) {  // the same pair vector as the pair pass (pair_vector.hpp)
      const GhostFrame& g = GF[j - no];
      const PackedParticle& src = P[static_cast<std::size_t>(g.source)];
      const Vec2 d = image_pair_vector(g, src.x, src.y, a.x, a.y);
      dx = d.x();
      dy = d.y();
    }
    const double r2 = dx * dx + dy * dy;
    if (r2 >= support2) return;
    const double r = std::sqrt(r2);
    const double wd = kern.abs_derivative(r);
    const double wr = wd / r;
    const double gx = wr * dx, gy = wr * dy;  // ∇_i W
    const double dq[5] = {c.vx - a.vx, c.vy - a.vy, c.sxx - a.sxx, c.syy - a.syy, c.sxy - a.sxy};
    // i side: V_j; j side: ∇_j W ⊗ x_ji = ∇_i W ⊗ x_ij and V_i (q_i − q_j) ∇_j W = V_i Δq ∇_i W.
    auto add = [&](std::size_t k, double V) {
      double* m = acc + k * K;
      m[0] += V * gx * dx;
      m[1] += V * gx * dy;
      m[2] += V * gy * dx;
      m[3] += V * gy * dy;
      for (int f = 0; f < F; ++f) {
        m[4 + 2 * f] += V * dq[f] * gx;
        m[5 + 2 * f] += V * dq[f] * gy;
      }
    };
    add(i, c.vol);
    if (j < no) add(j, a.vol);
  };
  auto store_fn = [&](std::size_t k, const double* m) {
    Mat2 M;
    M << m[0], m[1], m[2], m[3];
    FieldGradients& g = grad_[k];
    const double det = M.determinant();
    // A full interior neighbourhood gives M ≈ I (det ≈ 1); a corner about 1/4. Below 0.05
    // the particle has too few neighbours for a meaningful gradient.
    if (!(std::fabs(det) > 0.05)) {
      g = FieldGradients{};
      grad_valid_[k] = 0;
      return;
    }
    grad_valid_[k] = 1;
    const Mat2 Minv = M.inverse();
    // raw_q = M g  →  g = M⁻¹ raw_q (exact for linear fields).
    auto grad = [&](int f) { return Vec2(Minv * Vec2(m[4 + 2 * f], m[5 + 2 * f])); };
    const Vec2 gvx = grad(0), gvy = grad(1);
    g.dv << gvx.x(), gvx.y(), gvy.x(), gvy.y();
    if constexpr (F == 5) {
      g.dsxx = grad(2);
      g.dsyy = grad(3);
      g.dsxy = grad(4);
    }
  };
  accumulate_pairs<K>(no, pairs.size(), thread_acc_, pair_fn, store_fn);
  b.refresh_gradients(s, grad_);
}

}  // namespace shard
