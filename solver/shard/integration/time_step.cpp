#include "shard/integration/time_step.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <omp.h>

#include "shard/interaction/rates.hpp"
#include "shard/simd/pack.hpp"

namespace shard {

StepVote stable_time_step(const ParticleStore& s, const Rates& r, double h, double cfl) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  const std::size_t n = s.n_owned;
  const bool with_acc = !r.ax.empty();
  const double *cL = s.cL.data(), *vx = s.vx.data(), *vy = s.vy.data();
  const double *ax = with_acc ? r.ax.data() : nullptr, *ay = with_acc ? r.ay.data() : nullptr;
  const bool hoop = with_acc && !r.hx.empty();  // the total acceleration (Rates::acceleration)
  const double *hx = hoop ? r.hx.data() : nullptr, *hy = hoop ? r.hy.data() : nullptr;
  // The two bounds of the particles k … k + W − 1, on packs (simd/pack.hpp); |a| =
  // sqrt(a_x² + a_y²), as Vec2::norm forms it.
  auto cfl_pack = [=]<int W>(simd::Pack<W>, std::size_t k) {
    using R = simd::Pack<W>;
    const R x = R::load(vx + k), y = R::load(vy + k);
    const R speed = R::load(cL + k) + simd::sqrt(x * x + y * y);
    return simd::select(speed > R(0.0), R(cfl * h) / speed, R(inf));
  };
  auto acc_pack = [=]<int W>(simd::Pack<W>, std::size_t k) {
    using R = simd::Pack<W>;
    if (!with_acc) return R(inf);
    R x = R::load(ax + k), y = R::load(ay + k);
    if (hoop) x = x + R::load(hx + k), y = y + R::load(hy + k);
    const R a = simd::sqrt(x * x + y * y);
    return simd::select(a > R(0.0), R(0.25) * simd::sqrt(R(h) / a), R(inf));
  };
  auto cfl_of = [&](std::size_t k) { return cfl_pack(simd::Pack<1>(0.0), k).lane(0); };
  auto acc_of = [&](std::size_t k) { return acc_pack(simd::Pack<1>(0.0), k).lane(0); };
  // Each thread takes the smallest bound of its share of the rows (a minimum is exact, in any
  // order); then the thread whose share holds the overall minimum finds its first particle
  // attaining it, CFL before acceleration at one particle. So the vote is the same for any
  // thread count: the first particle attaining the minimum.
  double best = inf;
  std::size_t first = n;
#pragma omp parallel
  {
    const auto t = static_cast<std::size_t>(omp_get_thread_num());
    const auto T = static_cast<std::size_t>(omp_get_num_threads());
    const std::size_t lo = n * t / T, hi = n * (t + 1) / T;
    constexpr int W = simd::kWidth;
    using R = simd::Pack<W>;
    R least(inf);
    std::size_t k = lo;
    // Every bound is a number or +inf: a NaN speed or acceleration fails the select's test.
    for (; k + W <= hi; k += W) {
      least = simd::min(cfl_pack(R(0.0), k), least);
      least = simd::min(acc_pack(R(0.0), k), least);
    }
    double mine = inf;
    for (int l = 0; l < W; ++l) mine = std::min(mine, least.lane(l));
    for (; k < hi; ++k) mine = std::min(std::min(mine, cfl_of(k)), acc_of(k));
#pragma omp critical(shard_step_vote)
    best = std::min(best, mine);
#pragma omp barrier
    if (mine == best && best < inf) {
      k = lo;
      while (k < hi && !(cfl_of(k) == best || acc_of(k) == best)) ++k;
#pragma omp critical(shard_step_vote)
      first = std::min(first, k);
    }
  }
  StepVote v;
  v.dt = best;
  if (first >= n) return v;  // no particle bounds the step: dt = inf, particle 0
  v.particle = first;
  v.bound = cfl_of(first) == best ? StepVote::Bound::cfl : StepVote::Bound::acceleration;
  return v;
}

}  // namespace shard
