#include "shard/integration/time_step.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "shard/interaction/rates.hpp"

namespace shard {

StepVote stable_time_step(const ParticleStore& s, const Rates& r, double h, double cfl) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  auto cfl_of = [&](std::size_t k) {
    const double speed = s.cL[k] + std::sqrt(s.vx[k] * s.vx[k] + s.vy[k] * s.vy[k]);
    return speed > 0.0 ? cfl * h / speed : inf;
  };
  auto acc_of = [&](std::size_t k) {
    if (r.ax.empty()) return inf;
    const double a = r.acceleration(k).norm();
    return a > 0.0 ? 0.25 * std::sqrt(h / a) : inf;
  };
  // One pass: each thread keeps its first smallest bound (CFL before acceleration at one
  // particle), and the threads' candidates are merged by (dt, particle). The minimum is
  // exact, so the vote is the same for any thread count: the first particle attaining it.
  StepVote v;
  v.dt = inf;
  v.particle = s.n_owned;
#pragma omp parallel
  {
    StepVote mine = v;
#pragma omp for schedule(static) nowait
    for (std::size_t k = 0; k < s.n_owned; ++k) {
      const double c = cfl_of(k), a = acc_of(k);
      if (c < mine.dt) mine = {c, k, StepVote::Bound::cfl};
      if (a < mine.dt) mine = {a, k, StepVote::Bound::acceleration};
    }
#pragma omp critical(shard_step_vote)
    if (mine.dt < v.dt || (mine.dt == v.dt && mine.particle < v.particle)) v = mine;
  }
  if (v.particle == s.n_owned) v.particle = 0;  // no particle bounds the step
  return v;
}

}  // namespace shard
